import unittest

from damn_behaviors.regions import inside, parse_regions, region_at


class TestRegions(unittest.TestCase):
    def test_inside_square_and_concave(self):
        sq = [(0, 0), (10, 0), (10, 10), (0, 10)]
        self.assertTrue(inside(sq, 5, 5))
        self.assertFalse(inside(sq, 11, 5))
        u = [(0, 0), (9, 0), (9, 9), (6, 9), (6, 3), (3, 3), (3, 9), (0, 9)]  # a U
        self.assertTrue(inside(u, 1, 5))
        self.assertFalse(inside(u, 4.5, 6))  # in the notch

    def test_first_region_wins(self):
        regions = parse_regions([{'name': 'a', 'mode': 'road', 'polygon': [[0, 0], [10, 0], [10, 10]]},
                                 {'name': 'b', 'mode': 'field', 'polygon': [[-5, -5], [20, -5], [20, 20], [-5, 20]]}])
        self.assertEqual(region_at(regions, 8, 1)['mode'], 'road')
        self.assertEqual(region_at(regions, 1, 8)['mode'], 'field')
        self.assertIsNone(region_at(regions, 50, 50))

    def test_bad_regions_name_the_entry(self):
        for raw, key in [(3, '~regions'), ([{'name': 'a'}], '~regions[0]'),
                         ([{'name': 'a', 'mode': 'm', 'polygon': [[0, 0], [1, 1]]}], '~regions[0]/polygon')]:
            with self.assertRaises(ValueError) as ctx:
                parse_regions(raw)
            self.assertTrue(str(ctx.exception).startswith(key + ':'), str(ctx.exception))


if __name__ == '__main__':
    unittest.main()
