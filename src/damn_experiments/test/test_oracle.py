"""damn_experiments.oracle: damn_sim's feasible run on world files written here (a wall with a
gap the car fits through, and one it does not), its answers cached in oracle.yaml, and the
rows of a batch annotated and summarized against them."""
import os
import shutil
import tempfile
import unittest

import yaml
from damn_experiments import oracle


def wall_world(gap):
    half, length = gap / 2.0, 12.0 - gap / 2.0
    return {'size': [40, 24], 'start': {'x': -12, 'y': 0, 'yaw': 0}, 'goal': {'x': 12, 'y': 0, 'tolerance': 2},
            'obstacles': [{'type': 'box', 'pose': [0, half + length / 2, 0], 'size': [1, length, 2]},
                          {'type': 'box', 'pose': [0, -half - length / 2, 0], 'size': [1, length, 2]}]}


class TestOracle(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='damn_oracle_')
        self.wide, self.narrow = (os.path.join(self.dir, n) for n in ('wide.yaml', 'narrow.yaml'))
        for path, gap in ((self.wide, 3.0), (self.narrow, 1.8)):
            with open(path, 'w') as f:
                yaml.safe_dump(wall_world(gap), f)

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_verdicts_cache_and_summary(self):
        answers = oracle.check_all([self.wide, self.narrow], self.dir)
        wide, narrow = answers[self.wide], answers[self.narrow]
        self.assertEqual(wide['verdict'], 'feasible')
        self.assertTrue(20.0 < wide['path_length'] < 26.0, wide)
        self.assertEqual(narrow['verdict'], 'infeasible')
        self.assertFalse(narrow['feasible'])
        # Cached: the same worlds again come from oracle.yaml (an edited answer shows through).
        path = os.path.join(self.dir, oracle.CACHE)
        with open(path) as f:
            cache = yaml.safe_load(f)
        self.assertEqual(sorted(a['world'] for a in cache.values()), ['narrow.yaml', 'wide.yaml'])
        for a in cache.values():
            a['seconds'] = -1.0
        with open(path, 'w') as f:
            yaml.safe_dump(cache, f)
        self.assertEqual(oracle.check_all([self.wide], self.dir)[self.wide]['seconds'], -1.0)
        # A copy of a world (a generated world in each mode's folder) is the same world once.
        copy = os.path.join(self.dir, 'copy_of_wide.yaml')
        shutil.copy(self.wide, copy)
        both = oracle.check_all([self.wide, copy, self.narrow], self.dir)
        self.assertEqual(len(both), 3)
        self.assertEqual(len(oracle.distinct(both)), 2)
        # Other options are another answer: a 0.6 m margin makes the wide gap too narrow too.
        self.assertFalse(oracle.check_all([self.wide], self.dir, ['--margin', '0.6'])[self.wide]['feasible'])
        rows = [{'world': self.wide, 'reached_goal': True, 'collisions': 0, 'time_to_goal': 2 * wide['path_length'] / 3},
                {'world': self.narrow, 'reached_goal': False, 'collisions': 0, 'time_to_goal': None}]
        oracle.annotate(rows, oracle.read([self.dir]), 3.0)
        self.assertAlmostEqual(rows[0]['time_vs_oracle'], 2.0)
        self.assertEqual(oracle.summary(rows), (1, 2, 1, 2.0))
        self.assertIn('1 of 2 worlds feasible', oracle.summary_line(rows))

    def test_a_bad_world_is_an_error_answer(self):
        bad = os.path.join(self.dir, 'bad.yaml')
        with open(bad, 'w') as f:
            f.write('size: [40]\n')
        a = oracle.check(bad)
        self.assertEqual(a['verdict'], 'error')
        self.assertIsNone(a['feasible'])


if __name__ == '__main__':
    unittest.main()
