"""run_claims --summarize: the claims table from saved run_batch results (the script itself,
run as a user runs it, on result files written here)."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospkg
import yaml

SCRIPT = os.path.join(rospkg.RosPack().get_path('damn_experiments'), 'scripts', 'run_claims')


def result(goal, collisions=0, time=None, clearance=None, rate=0.0):
    return {'reached_goal': goal, 'collisions': collisions, 'time_to_goal': time, 'min_clearance': clearance,
            'mean_abs_curvature_rate': rate, 'world': 'w.yaml'}


class TestRunClaimsSummary(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='run_claims_')

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, sub, rows):
        os.makedirs(os.path.join(self.dir, sub))
        for i, r in enumerate(rows):
            with open(os.path.join(self.dir, sub, 'result_w%d_%s.yaml' % (i, r.get('run_id', i))), 'w') as f:
                yaml.safe_dump(r, f)

    def table(self, *args, **kwargs):
        summarize = ['--summarize'] + list(kwargs.get('folders', []))
        p = subprocess.run([sys.executable, SCRIPT] + summarize + ['--out-dir', self.dir, '--examples',
                            '--config', os.path.join(self.dir, 'unused.yaml')] + list(args),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        # Exit status 1 exactly when a run left no result.
        self.assertEqual(p.returncode, kwargs.get('status', 0), p.stderr)
        return {tuple(c.strip() for c in line.split('|')[1:3]): [c.strip() for c in line.split('|')[3:-1]]
                for line in p.stdout.splitlines() if line.startswith('| damn') or line.startswith('| priority')}

    def test_success_collisions_and_medians_over_the_successful_runs(self):
        # 3 goals (one with a collision: not a success), 1 timeout; the medians ignore both.
        self.write('damn_oa75', [result(True, 0, 30.0, 0.5, 0.01), result(True, 0, 40.0, 0.7, 0.03),
                                 result(True, 1, 99.0, 0.0, 0.9), result(False, 0, None, 0.2, 0.5)])
        self.write('priority_oa75', [result(True, 0, 50.0, 0.3, 0.02)])
        rows = self.table('--generate', '4', '--modes', 'damn', 'priority', '--weights', 'oa75', status=1)
        self.assertEqual(rows[('damn', '0.75 / 0.25')], ['2/4 (50%)', '1', '35.0', '0.60', '0.020', '-', '-'])
        # Fewer results than runs expected (run_batch's wall-clock limit): the missing ones fail.
        self.assertEqual(rows[('priority', '0.75 / 0.25')], ['1/4 (25%)', '0', '50.0', '0.30', '0.020', '-', '-'])

    def test_no_success_prints_dashes(self):
        self.write('damn_oa90', [result(False, 0, None, 0.2, 0.5)])
        rows = self.table('--generate', '1', '--modes', 'damn', '--weights', 'oa90')
        self.assertEqual(rows[('damn', '0.9 / 0.1')], ['0/1 (0%)', '0', '-', '-', '-', '-', '-'])
        # and a batch picture from the saved results
        self.assertTrue(os.path.isfile(os.path.join(self.dir, 'damn_oa90', 'batch.png')))

    def test_result_folders_merge_each_run_once(self):
        # Two machines' folders: run b is in both (the same run_id), each has one of its own.
        a, b, c = (dict(result(True, 0, t, 0.5), run_id=i) for t, i in ((30.0, 'a'), (40.0, 'b'), (50.0, 'c')))
        self.write('m1/damn_oa75', [a, b])
        self.write('m2/damn_oa75', [b, c])
        rows = self.table('--generate', '3', '--modes', 'damn', '--weights', 'oa75',
                          folders=[os.path.join(self.dir, 'm1'), os.path.join(self.dir, 'm2')])
        self.assertEqual(rows[('damn', '0.75 / 0.25')], ['3/3 (100%)', '0', '40.0', '0.50', '0.000', '-', '-'])
        self.assertTrue(os.path.isfile(os.path.join(self.dir, 'damn_oa75', 'batch.png')))

    def test_coupled_rows_beside_the_independent_ones(self):
        # --arbitration independent coupled: the coupled arbiter's batch in <mode>_<weights>_coupled.
        self.write('damn_oa75', [result(True, 0, 30.0, 0.5), result(False, 0, None, 0.2)])
        self.write('damn_oa75_coupled', [result(True, 0, 20.0, 0.4), result(True, 0, 26.0, 0.6)])
        rows = self.table('--generate', '2', '--modes', 'damn', '--weights', 'oa75', '--arbitration', 'independent',
                          'coupled', '--coupled-config', os.path.join(self.dir, 'unused_coupled.yaml'))
        self.assertEqual(rows[('damn', '0.75 / 0.25')][:3], ['1/2 (50%)', '0', '30.0'])
        self.assertEqual(rows[('damn (coupled)', '0.75 / 0.25')][:4], ['2/2 (100%)', '0', '23.0', '0.50'])
        self.assertTrue(os.path.isfile(os.path.join(self.dir, 'damn_oa75_coupled', 'batch.png')))

    def test_no_runs_prints_no_rate(self):
        rows = self.table('--generate', '0', '--modes', 'damn', '--weights', 'oa75')
        self.assertEqual(rows[('damn', '0.75 / 0.25')], ['-', '0', '-', '-', '-', '-', '-'])

    def test_success_over_the_oracle_feasible_worlds(self):
        # The oracle's answers (oracle.yaml, as run_claims writes it): a and b feasible (30 m
        # and 60 m at the default 3 m/s: 10 s and 20 s), c not. c's timeout is not a failure
        # over the feasible worlds; b's is.
        with open(os.path.join(self.dir, 'oracle.yaml'), 'w') as f:
            yaml.safe_dump({'k1': {'world': 'a.yaml', 'feasible': True, 'path_length': 30.0, 'args': []},
                            'k2': {'world': 'b.yaml', 'feasible': True, 'path_length': 60.0, 'args': []},
                            'k3': {'world': 'c.yaml', 'feasible': False, 'path_length': 0.0, 'args': []},
                            'k4': {'world': 'a.yaml', 'feasible': False, 'path_length': 0.0,
                                   'args': ['--margin', '1']}}, f)
        a = dict(result(True, 0, 25.0, 0.5), world='/x/a.yaml')
        b = dict(result(False, 0, None, 0.5), world='/x/b.yaml')
        c = dict(result(False, 0, None, 0.5), world='/x/c.yaml')
        self.write('damn_oa75', [a, b, c])
        rows = self.table('--generate', '3', '--modes', 'damn', '--weights', 'oa75')
        self.assertEqual(rows[('damn', '0.75 / 0.25')], ['1/3 (33%)', '0', '25.0', '0.50', '0.000', '1/2 (50%)', '2.50'])
        rows = self.table('--generate', '3', '--modes', 'damn', '--weights', 'oa75', '--cruise-speed', '6')
        self.assertEqual(rows[('damn', '0.75 / 0.25')][-1], '5.00')
        # The answers of other oracle options: a.yaml infeasible with a 1 m margin.
        rows = self.table('--generate', '3', '--modes', 'damn', '--weights', 'oa75', '--oracle-arg=--margin',
                          '--oracle-arg=1')
        self.assertEqual(rows[('damn', '0.75 / 0.25')][-2:], ['-', '-'])


if __name__ == '__main__':
    unittest.main()
