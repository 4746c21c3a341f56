import unittest

from damn_arbiter.weight_sets import WeightSetError, parse_modes


class TestWeightSets(unittest.TestCase):
    def test_parses_nested_modes(self):
        modes = parse_modes({'road': {'turn': {'b': 0.2, 'a': 0.8}, 'speed': {'c': 1}}})
        self.assertEqual(modes['road']['turn'], [('a', 0.8), ('b', 0.2)])
        self.assertEqual(modes['road']['speed'], [('c', 1.0)])

    def test_errors_name_the_key(self):
        cases = [
            ({}, '~modes'),
            ({'road': 3}, '~modes/road'),
            ({'road': {'turn': []}}, '~modes/road/turn'),
            ({'road': {'turn': {'a': 'x'}}}, '~modes/road/turn/a'),
            ({'road': {'turn': {'a': -1}}}, '~modes/road/turn/a'),
            ({'road': {'turn': {'a': float('nan')}}}, '~modes/road/turn/a'),
            ({'road': {'turn': {'a': True}}}, '~modes/road/turn/a'),
        ]
        for raw, key in cases:
            with self.assertRaises(WeightSetError) as ctx:
                parse_modes(raw)
            self.assertTrue(str(ctx.exception).startswith(key + ':'), str(ctx.exception))


if __name__ == '__main__':
    unittest.main()
