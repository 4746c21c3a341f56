"""Python side of damn_behaviors: the Behavior helper (same voting contract as the C++ base)."""
