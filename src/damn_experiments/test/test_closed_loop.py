"""The paper's claims, small: the closed-loop batch that `make test` keeps (the full table
is scripts/run_claims). Real simulator, real arbiters and behaviors (damn_bringup's
config/demo.yaml), through run_batch."""
import glob
import os
import subprocess
import tempfile
import unittest

import rospkg
import yaml

DEMO_CONFIG = os.path.join(rospkg.RosPack().get_path('damn_bringup'), 'config', 'demo.yaml')
COUPLED_CONFIG = os.path.join(rospkg.RosPack().get_path('damn_bringup'), 'config', 'coupled.yaml')
WORLDS = os.path.join(rospkg.RosPack().get_path('damn_sim'), 'worlds')


def batch(worlds, mode, weights='', config=DEMO_CONFIG, timeout=120, arbitration='independent'):
    out = tempfile.mkdtemp(prefix='damn_closed_loop_%s_' % mode)
    args = ['rosrun', 'damn_experiments', 'run_batch'] + worlds + [
        # One run at a time, as before the Dask engine: on CI's 2 cores, with make test's other
        # load, two closed-loop runs at real_time_factor 4 made the dead end flaky.
        '--jobs', '1', '--real-time-factor', '4', '--timeout', str(timeout), '--out-dir', out,
        '--arg', 'driver:=damn', '--arg', 'behaviors_config:=' + config,
        '--arg', 'mode:=' + mode, '--arg', 'arbitration:=' + arbitration]
    if weights:
        args += ['--arg', 'weights:=' + weights]
    subprocess.run(args, check=True, timeout=900)
    results = {}
    for path in sorted(glob.glob(os.path.join(out, 'result_*.yaml'))):
        with open(path) as f:
            r = yaml.safe_load(f)
        results[os.path.basename(r['world'])] = r
    return results


class TestClosedLoop(unittest.TestCase):
    def test_damn_reaches_goals_without_collisions_for_both_weight_pairs(self):
        worlds = [os.path.join(WORLDS, w) for w in ('slalom.yaml', 'winding_road.yaml')]
        for weights in ('oa75', 'oa90'):
            results = batch(worlds, 'damn', weights)
            self.assertEqual(len(results), 2, results)
            for world, r in results.items():
                self.assertTrue(r['reached_goal'], '%s %s: %s' % (weights, world, r['outcome']))
                self.assertEqual(r['collisions'], 0, '%s %s' % (weights, world))

    def test_the_coupled_arbiter_reaches_goals_and_backs_out_of_a_dead_end(self):
        # config/coupled.yaml: obstacle avoidance and limit turn vote turn x speed grids, one
        # coupled arbiter decides both; backing up goes through the grid too.
        worlds = [os.path.join(WORLDS, 'slalom.yaml'),
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), 'worlds', 'dead_end.yaml')]
        results = batch(worlds, 'damn', config=COUPLED_CONFIG, arbitration='coupled')
        self.assertEqual(len(results), 2, results)
        for world, r in results.items():
            self.assertTrue(r['reached_goal'], '%s: %s' % (world, r['outcome']))
            self.assertEqual(r['collisions'], 0, world)

    def test_backing_up_gets_out_of_a_dead_end_and_forward_only_does_not(self):
        world = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'worlds', 'dead_end.yaml')
        r = batch([world], 'damn', timeout=90)['dead_end.yaml']
        self.assertTrue(r['reached_goal'], r)
        self.assertEqual(r['collisions'], 0, r)
        # The same behaviors, forward only: stuck at the end wall until the timeout.
        with open(DEMO_CONFIG) as f:
            config = yaml.safe_load(f)
        for behavior in ('obstacle_avoidance', 'geofence'):
            config.setdefault(behavior, {})['back_up'] = {'enabled': False}
        path = os.path.join(tempfile.mkdtemp(prefix='damn_forward_only_'), 'forward_only.yaml')
        with open(path, 'w') as f:
            yaml.safe_dump(config, f)
        r = batch([world], 'damn', config=path, timeout=40)['dead_end.yaml']
        self.assertFalse(r['reached_goal'], r)
        self.assertEqual(r['outcome'], 'timeout', r)
        self.assertEqual(r['collisions'], 0, r)
