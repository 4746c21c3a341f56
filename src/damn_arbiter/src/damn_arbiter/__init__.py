"""Python helpers of damn_arbiter (mode manager weight sets, scripted votes)."""
