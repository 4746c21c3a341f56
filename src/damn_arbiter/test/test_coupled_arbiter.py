#!/usr/bin/env python3
"""rostest: the coupled arbiter nodelet (turn x speed) with a VoteGrid voter and 1-D voters on
either axis, bad input, expiry, veto, set_weights through the mode manager, and the command mux
driving its one decision."""
import math
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from damn_msgs.msg import ArbiterState, Command, VoteArray, VoteAxis, VoteGrid
from damn_msgs.srv import SetWeights
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import String

NT, NS = 41, 11          # test/config/coupled_test.yaml
TURNS = [-0.2 + 0.01 * i for i in range(NT)]
SPEEDS = [0.5 * j for j in range(NS)]
TIMEOUT = 0.5            # vote_timeout


def grid_msg(votes, name='avoid', axes=(('turn', -0.2, 0.2, NT), ('speed', 0.0, 5.0, NS))):
    m = VoteGrid()
    m.header.stamp = rospy.Time.now()
    m.behavior = name
    m.axes = [VoteAxis(name=n, min=lo, max=hi, count=c) for n, lo, hi, c in axes]
    m.votes = votes
    return m


def line_msg(votes, lo, hi, name='goal'):
    m = VoteArray()
    m.header.stamp = rospy.Time.now()
    m.behavior = name
    m.min, m.max = lo, hi
    m.votes = votes
    return m


def expected(parts):
    """Independent decision: weighted sum of (weight, grid) parts, best non-vetoed option
    (first of equals in row-major order: no ties here), parabola per axis."""
    total = sum(w for w, _, _ in parts)
    comb = [sum(w * g[i] for w, g, _ in parts) / total for i in range(NT * NS)]
    vetoed = [any(veto and g[i] <= -1.0 + 1e-6 for _, g, veto in parts) for i in range(NT * NS)]
    best = max((i for i in range(NT * NS) if not vetoed[i]), key=lambda i: comb[i])
    it, js = divmod(best, NS)

    def refine(a, b, c, va, vc):
        den = a - 2 * b + c
        if den >= 0:
            return 0.0
        off = max(-0.5, min(0.5, 0.5 * (a - c) / den))
        return 0.0 if (off < 0 and va) or (off > 0 and vc) else off
    ot = refine(comb[best - NS], comb[best], comb[best + NS], vetoed[best - NS], vetoed[best + NS]) \
        if 0 < it < NT - 1 else 0.0
    os_ = refine(comb[best - 1], comb[best], comb[best + 1], vetoed[best - 1], vetoed[best + 1]) \
        if 0 < js < NS - 1 else 0.0
    return TURNS[it] + ot * 0.01, SPEEDS[js] + os_ * 0.5


def bump(ct, cs, wt=0.05, ws=1.0):
    """A grid vote peaked (+1) at (ct, cs), -0.9 far away: no veto of its own."""
    return [1.9 * math.exp(-((k - ct) / wt) ** 2 - ((v - cs) / ws) ** 2) - 0.9 for k in TURNS for v in SPEEDS]


def wait_for(pred, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline and not rospy.is_shutdown():
        value = pred()
        if value:
            return value
        time.sleep(0.01)
    raise AssertionError('timed out after %.1f s waiting for %s' % (timeout, what))


class Latest:
    def __init__(self, topic, cls):
        self.lock = threading.Lock()
        self.msgs = []
        rospy.Subscriber(topic, cls, self.cb, queue_size=50)

    def cb(self, msg):
        with self.lock:
            self.msgs.append((time.time(), msg))
            del self.msgs[:-500]

    def after(self, t, pred, timeout, what):
        def find():
            with self.lock:
                for rt, m in self.msgs:
                    if rt >= t and pred(m):
                        return m
            return None
        return wait_for(find, timeout, what)


def row(state, name):
    return next(b for b in state.behaviors if b.name == name)


class TestCoupledArbiter(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_coupled_arbiter')
        cls.grid = rospy.Publisher('damn/drive/votes', VoteGrid, queue_size=10)
        cls.turn = rospy.Publisher('damn/turn/votes', VoteArray, queue_size=10)
        cls.speed = rospy.Publisher('damn/speed/votes', VoteArray, queue_size=10)
        cls.state = Latest('damn/drive/state', ArbiterState)
        cls.command = Latest('damn/command', Command)
        cls.diag = Latest('/diagnostics', DiagnosticArray)
        for p in (cls.grid, cls.turn, cls.speed):
            wait_for(lambda: p.get_num_connections() > 0, 20, 'the arbiter to subscribe to %s' % p.name)
        wait_for(lambda: cls.state.msgs, 20, 'a coupled state')
        cls.stop = threading.Event()
        cls.avoid_votes = bump(0.05, 2.0)
        cls.goal_turn = [2 * math.exp(-((k + 0.1) / 0.05) ** 2) - 1 for k in TURNS]
        cls.goal_speed = [2 * math.exp(-((v - 3.0) / 1.0) ** 2) - 1 for v in SPEEDS]
        cls.publishing = True
        cls.thread = threading.Thread(target=cls.keep_voting)
        cls.thread.start()

    @classmethod
    def tearDownClass(cls):
        cls.stop.set()
        cls.thread.join()

    @classmethod
    def keep_voting(cls):
        """avoid's grid at 10 Hz while `publishing` (its votes: avoid_votes), goal's two lines always."""
        while not cls.stop.is_set() and not rospy.is_shutdown():
            if cls.publishing:
                cls.grid.publish(grid_msg(cls.avoid_votes))
            cls.turn.publish(line_msg(cls.goal_turn, -0.2, 0.2))
            cls.speed.publish(line_msg(cls.goal_speed, 0.0, 5.0))
            time.sleep(0.1)

    def test_1_grid_and_lines_fuse_on_one_grid(self):
        goal_turn, goal_speed = self.goal_turn, self.goal_speed
        s = self.state.after(time.time(), lambda m: m.valid and row(m, 'goal').active and row(m, 'goal').accepted >= 2
                             and row(m, 'avoid').active, 5, 'both behaviors fresh')
        self.assertEqual([a.name for a in s.axes], ['turn', 'speed'])
        self.assertEqual([a.count for a in s.axes], [NT, NS])
        self.assertEqual(len(s.combined), NT * NS)
        # goal's two lines: their mean on the grid
        goal_grid = [(goal_turn[i] + goal_speed[j]) / 2 for i in range(NT) for j in range(NS)]
        for i in range(0, NT * NS, 37):
            self.assertAlmostEqual(row(s, 'goal').votes[i], goal_grid[i], places=5)
        turn, speed = expected([(0.6, self.avoid_votes, True), (0.4, goal_grid, False)])
        self.assertAlmostEqual(s.commands[0], turn, places=5)
        self.assertAlmostEqual(s.commands[1], speed, places=5)
        self.assertAlmostEqual(s.command, s.commands[0], places=9)
        # The mux drives that one decision.
        c = self.command.after(time.time(), lambda m: m.valid, 2, 'a valid command')
        self.assertAlmostEqual(c.curvature, turn, places=4)
        self.assertAlmostEqual(c.speed, speed, places=4)

    def test_2_bad_input_is_refused_and_counted(self):
        t0 = time.time()
        bad = [
            grid_msg(self.avoid_votes, axes=(('speed', 0.0, 5.0, NS), ('turn', -0.2, 0.2, NT))),  # wrong order
            grid_msg(self.avoid_votes[:-1]),                                                   # counts != votes
            grid_msg([float('nan')] + self.avoid_votes[1:]),                                    # NaN
            grid_msg(self.avoid_votes, axes=(('turn', 0.2, -0.2, NT), ('speed', 0.0, 5.0, NS))),  # min > max
        ]
        for m in bad:
            self.grid.publish(m)
        self.turn.publish(line_msg([0.0] * 5, -0.2, 0.2, name='stranger'))

        def counts():
            for _, arr in reversed(self.diag.msgs[-50:]):
                for st in arr.status:
                    kv = {v.key: v.value for v in st.values}
                    if kv.get('behavior avoid rejected wrong_axes') == '1' and \
                            kv.get('behavior avoid rejected bad_grid') == '1':
                        return kv
            return None
        kv = wait_for(counts, 5, 'rejection counts in /diagnostics')
        self.assertEqual(kv['behavior avoid rejected non_finite'], '1')
        self.assertEqual(kv['behavior avoid rejected bad_range'], '1')
        self.assertEqual(kv['rejected unknown_behavior stranger'], '1')
        s = self.state.after(t0, lambda m: row(m, 'avoid').rejected >= 4, 5, 'four rejections in the state')
        self.assertTrue(s.valid)
        for v in list(s.commands) + list(s.smoothed):
            self.assertTrue(math.isfinite(v))

    def test_3_veto_limits_speed_on_every_arc(self):
        votes = list(self.avoid_votes)
        for i in range(NT):
            for j in range(NS):
                if SPEEDS[j] > 1.0:
                    votes[i * NS + j] = -1.0
        type(self).avoid_votes = votes
        s = self.state.after(time.time(), lambda m: m.valid and m.vetoed[5 * NS + 10], 5, 'the veto in force')
        self.assertLessEqual(s.commands[1], 1.0 + 1e-9)
        self.assertEqual(sum(s.vetoed), NT * 8)  # 1.5 .. 5 m/s on every arc
        c = self.command.after(time.time(), lambda m: m.valid, 2, 'a valid command')
        self.assertLessEqual(c.speed, 1.0 + 1e-6)

    def test_4_weights_through_the_mode_manager(self):
        pub = rospy.Publisher('damn/mode', String, queue_size=1, latch=True)
        wait_for(lambda: pub.get_num_connections() > 0, 10, 'the mode manager to subscribe')
        pub.publish(String(data='goal_heavy'))
        s = self.state.after(time.time(), lambda m: m.weight_set == 'goal_heavy', 10, 'the weight set')
        self.assertAlmostEqual(row(s, 'goal').weight, 0.9, places=5)
        self.assertAlmostEqual(row(s, 'avoid').weight, 0.1, places=5)
        rospy.wait_for_service('damn/drive/set_weights', 5)
        res = rospy.ServiceProxy('damn/drive/set_weights', SetWeights)(['avoid', 'goal'], [0.6, 0.4], 'back')
        self.assertTrue(res.success, res.message)

    def test_5_required_behavior_expires_and_the_vehicle_stops(self):
        type(self).publishing = False
        t0 = time.time()
        s = self.state.after(t0, lambda m: not m.valid, TIMEOUT + 1.0, 'the state invalid')
        self.assertIn('safety', s.reason)  # avoid is the only safety behavior
        self.assertEqual(list(s.commands), [0.0, 0.0])
        c = self.command.after(t0, lambda m: not m.valid, 2, 'a stop')
        self.assertEqual(c.speed, 0.0)
        type(self).publishing = True
        self.state.after(time.time(), lambda m: m.valid, 3, 'valid again')

    def test_6_a_recorded_bag_replays_exactly(self):
        """replay_bag re-arbitrates the coupled states of a bag from its VoteGrids and VoteArrays."""
        tmp = tempfile.mkdtemp(prefix='coupled_bag_')
        bag = os.path.join(tmp, 'coupled.bag')
        topics = ['/damn/drive/votes', '/damn/turn/votes', '/damn/speed/votes', '/damn/drive/state']
        rec = subprocess.Popen(['rosbag', 'record', '-O', bag] + topics, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            for p in (self.grid, self.turn, self.speed):  # the arbiter and the recorder
                wait_for(lambda: p.get_num_connections() >= 2, 20, 'rosbag to subscribe to %s' % p.name)
            t0 = time.time()
            self.state.after(t0 + 3.0, lambda m: m.valid, 10, 'three seconds of valid states')
        finally:
            os.killpg(rec.pid, signal.SIGINT)
            rec.wait(30)
        try:
            out = subprocess.run(['rosrun', 'damn_arbiter', 'replay_bag', bag], stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, universal_newlines=True, timeout=60)
            self.assertEqual(out.returncode, 0, out.stdout)
            m = re.search(r'drive: (\d+) cycles, (\d+) replayed, (\d+) same, (\d+) differ', out.stdout)
            self.assertIsNotNone(m, out.stdout)
            self.assertGreater(int(m.group(3)), 20, out.stdout)  # 10 Hz for 3 s, plus the cycles on votes
            self.assertEqual(int(m.group(4)), 0, out.stdout)
            # and a what-if: goal alone decides, so the command moves to goal's turn (-0.1)
            out = subprocess.run(['rosrun', 'damn_arbiter', 'replay_bag', bag, '--weights', 'avoid=0', '--csv',
                                  os.path.join(tmp, 'whatif.csv')], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 universal_newlines=True, timeout=60)
            self.assertEqual(out.returncode, 0, out.stdout)
            rows = [line.split(',') for line in open(os.path.join(tmp, 'whatif.csv')).read().splitlines()[1:]]
            replayed = [float(r[7]) for r in rows if r[0] == 'drive' and r[5] == '1']
            self.assertTrue(replayed, out.stdout)
            for k in replayed:
                self.assertAlmostEqual(k, -0.1, delta=0.006)
        finally:
            shutil.rmtree(tmp)

    def test_7_dynamic_reconfigure_sets_both_sigmas_and_the_mode(self):
        client = dynamic_reconfigure.client.Client('coupled_arbiter', timeout=10)
        client.update_configuration({'smoothing_sigma': 0.02, 'smoothing_sigma_2': 0.3, 'mode': 'priority'})
        s = self.state.after(time.time(), lambda m: m.mode == 'priority' and list(m.axis_sigmas) == [0.02, 0.3], 5,
                             'the reconfigured sigmas and mode in the state')
        self.assertAlmostEqual(s.smoothing_sigma, 0.02)
        client.update_configuration({'smoothing_sigma': 0.0, 'smoothing_sigma_2': 0.0, 'mode': 'damn'})
        self.state.after(time.time(), lambda m: m.mode == 'damn' and list(m.axis_sigmas) == [0.0, 0.0], 5, 'back')


if __name__ == '__main__':
    rostest.rosrun('damn_arbiter', 'test_coupled', TestCoupledArbiter)
