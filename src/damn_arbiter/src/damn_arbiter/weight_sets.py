"""Weight sets for the mode manager.

A mode names one weight per behavior for each arbiter (command space)::

    modes:
      road:          {turn: {road_following: 0.8, obstacle_avoidance: 0.2}, speed: {...}}
      cross_country: {turn: {goal_seeking: 0.25, obstacle_avoidance: 0.75}}

An arbiter that a mode does not mention keeps its weights.
"""
import math


class WeightSetError(ValueError):
    """A bad ~modes parameter; the message names the offending key."""


def parse_modes(raw, param='~modes'):
    """Validate a ~modes parameter and return {mode: {space: [(behavior, weight), ...]}}."""
    if not isinstance(raw, dict) or not raw:
        raise WeightSetError('%s: must be a non-empty map of mode name to weight sets' % param)
    modes = {}
    for mode, spaces in raw.items():
        key = '%s/%s' % (param, mode)
        if not isinstance(spaces, dict) or not spaces:
            raise WeightSetError('%s: must map arbiter spaces (turn, speed, ...) to {behavior: weight}' % key)
        modes[mode] = {}
        for space, weights in spaces.items():
            skey = '%s/%s' % (key, space)
            if not isinstance(weights, dict) or not weights:
                raise WeightSetError('%s: must map behavior names to weights' % skey)
            pairs = []
            for behavior, weight in sorted(weights.items()):
                wkey = '%s/%s' % (skey, behavior)
                if isinstance(weight, bool) or not isinstance(weight, (int, float)):
                    raise WeightSetError('%s: weight must be a number, got %r' % (wkey, weight))
                if not math.isfinite(weight) or weight < 0:
                    raise WeightSetError('%s: weight must be finite and >= 0, got %r' % (wkey, weight))
                pairs.append((str(behavior), float(weight)))
            modes[mode][str(space)] = pairs
    return modes
