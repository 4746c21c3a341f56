#!/usr/bin/env python3
"""rostest: the Arbiter and CommandMux nodelets with real publishers at different rates."""
import math
import threading
import time
import unittest

import rospy
import rostest
from damn_msgs.msg import ArbiterState, Command, VoteArray
from damn_msgs.srv import SetWeights
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from std_msgs.msg import Bool, String
from std_srvs.srv import SetBool

TIMEOUT = 0.5    # turn arbiter's vote_timeout in test/config/arbiter_test.yaml
CYCLE = 0.1      # 10 Hz


def gaussian_votes(peak, width=0.05, lo=-0.2, hi=0.2, n=81):
    step = (hi - lo) / (n - 1)
    return [2.0 * math.exp(-((lo + i * step) - peak) ** 2 / (2 * width * width)) - 1.0 for i in range(n)]


def expected_command(weighted, sigma=0.01, lo=-0.2, hi=0.2, n=81):
    """Independent re-computation of the arbiter's result: weighted sum, Gaussian, parabola."""
    step = (hi - lo) / (n - 1)
    total = sum(w for w, _ in weighted)
    comb = [sum(w * v[i] for w, v in weighted) / total for i in range(n)]
    s = sigma / step
    r = int(math.ceil(3 * s))
    sm = []
    for i in range(n):
        js = [j for j in range(-r, r + 1) if 0 <= i + j < n]
        k = [math.exp(-0.5 * j * j / (s * s)) for j in js]
        sm.append(sum(kk * comb[i + j] for kk, j in zip(k, js)) / sum(k))
    p = max(range(n), key=lambda i: sm[i])
    a, b, c = sm[p - 1], sm[p], sm[p + 1]
    return lo + p * step + step * max(-0.5, min(0.5, 0.5 * (a - c) / (a - 2 * b + c)))


class Recorder:
    def __init__(self, topic, cls):
        self.lock = threading.Lock()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, cls, self.cb, queue_size=100)

    def cb(self, msg):
        with self.lock:
            self.msgs.append((time.time(), msg))
            del self.msgs[:-2000]

    def last(self):
        with self.lock:
            return self.msgs[-1][1] if self.msgs else None

    def since(self, t):
        with self.lock:
            return [(rt, m) for rt, m in self.msgs if rt >= t]


def wait_for(pred, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline and not rospy.is_shutdown():
        value = pred()
        if value:
            return value
        time.sleep(0.01)
    raise AssertionError('timed out after %.1f s waiting for %s' % (timeout, what))


def behavior(state, name):
    return next(b for b in state.behaviors if b.name == name)


class TestArbiterNodelets(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_arbiter_nodelets')
        cls.turn = Recorder('damn/turn/state', ArbiterState)
        cls.command = Recorder('damn/command', Command)
        cls.twist = Recorder('cmd_vel', Twist)
        cls.diag = Recorder('/diagnostics', DiagnosticArray)
        cls.probe = rospy.Publisher('damn/turn/votes', VoteArray, queue_size=20)
        cls.mode = rospy.Publisher('damn/mode', String, queue_size=1, latch=True)
        cls.estop = rospy.Publisher('damn/estop', Bool, queue_size=1, latch=True)
        for name in ('damn/turn/set_weights', 'a/enable', 'b/enable'):
            rospy.wait_for_service(name, timeout=30)
        cls.set_weights = rospy.ServiceProxy('damn/turn/set_weights', SetWeights)
        cls.enable = {n: rospy.ServiceProxy('%s/enable' % n, SetBool) for n in ('a', 'b')}
        wait_for(lambda: cls.probe.get_num_connections() > 0, 20, 'the arbiter to subscribe')

    def fresh_state(self, pred, timeout, what):
        start = time.time()
        return wait_for(lambda: next((m for _, m in reversed(self.turn.since(start)) if pred(m)), None), timeout, what)

    def both_active(self, s):
        return s.valid and behavior(s, 'a').active and behavior(s, 'b').active

    def test_01_fuses_two_rates_into_state_and_cmd_vel(self):
        s = self.fresh_state(self.both_active, 20, 'a and b active')
        want = expected_command([(0.8, gaussian_votes(0.04)), (0.2, gaussian_votes(-0.1))])
        self.assertAlmostEqual(s.command, want, delta=1e-5)
        self.assertTrue(-0.1 < s.command < 0.04)
        self.assertEqual(len(s.combined), 81)
        self.assertEqual(s.mode, 'damn')
        # At start-up the speed arbiter may not have votes yet: wait for the first valid command.
        t0 = time.time()
        c = wait_for(lambda: next((m for _, m in self.command.since(t0) if m.valid), None), 5, 'a valid damn/command')
        t = wait_for(lambda: next((m for _, m in self.twist.since(t0) if m.linear.x > 0), None), 5, 'cmd_vel moving')
        self.assertAlmostEqual(c.speed, 2.0, delta=0.05)
        self.assertAlmostEqual(t.linear.x, c.speed, delta=0.05)
        self.assertAlmostEqual(t.angular.z, t.linear.x * c.curvature, delta=0.01)
        # Both behaviors really publish at their own rates (10 Hz and 3 Hz): count the distinct
        # vote stamps (state stamp - age) each contributed over 1.5 s of states.
        t0 = time.time()
        window = wait_for(lambda: [m for rt, m in self.turn.since(t0)] if time.time() - t0 > 1.5 else None,
                          10, '1.5 s of states')
        stamps = {'a': set(), 'b': set()}
        for m in window:
            for n in stamps:
                if behavior(m, n).active:
                    stamps[n].add(round(m.header.stamp.to_sec() - behavior(m, n).age, 3))
        self.assertGreater(len(stamps['a']), 2 * len(stamps['b']), stamps)
        self.assertGreaterEqual(len(stamps['b']), 3, stamps)

    def test_02_set_weights_changes_outcome(self):
        res = self.set_weights(['a', 'b'], [0.2, 0.8], 'manual')
        self.assertTrue(res.success, res.message)
        s = self.fresh_state(lambda m: m.weight_set == 'manual' and self.both_active(m), 5, 'manual weights')
        self.assertLess(s.command, -0.05)
        bad = self.set_weights(['a', 'nobody'], [0.5, 0.5], 'bad')
        self.assertFalse(bad.success)
        self.assertIn('nobody', bad.message)
        self.assertTrue(self.set_weights(['a', 'b'], [0.8, 0.2], '').success)

    def test_03_mode_manager_switches_weight_sets(self):
        self.mode.publish(String('b_heavy'))
        s = self.fresh_state(lambda m: m.weight_set == 'b_heavy' and self.both_active(m), 10, 'b_heavy')
        self.assertAlmostEqual(behavior(s, 'b').weight, 0.9, places=5)
        self.assertLess(s.command, -0.05)
        current = wait_for(lambda: rospy.wait_for_message('damn/mode/current', String, timeout=5), 6, 'current mode')
        self.assertEqual(current.data, 'b_heavy')
        self.mode.publish(String('a_heavy'))
        s = self.fresh_state(lambda m: m.weight_set == 'a_heavy' and self.both_active(m), 10, 'a_heavy')
        want = expected_command([(0.9, gaussian_votes(0.04)), (0.1, gaussian_votes(-0.1))])
        self.assertAlmostEqual(s.command, want, delta=1e-5)

    def test_04_bad_input_rejected_counted_last_good_kept(self):
        good = VoteArray(behavior='probe', min=-0.2, max=0.2, votes=[-0.5 + i / 40.0 for i in range(41)])
        good.header.stamp = rospy.Time.now()
        self.probe.publish(good)
        s = self.fresh_state(lambda m: behavior(m, 'probe').active, 5, 'probe votes')
        kept = list(behavior(s, 'probe').votes)
        self.assertAlmostEqual(kept[40], 0.0, places=5)  # curvature 0 = probe option 20
        self.assertAlmostEqual(kept[1], -0.5 + 0.5 / 40.0, places=5)  # between probe options 0 and 1

        def bad(**kw):
            m = VoteArray(behavior='probe', min=-0.2, max=0.2, votes=[0.1] * 41)
            m.header.stamp = rospy.Time.now()
            for k, v in kw.items():
                setattr(m, k, v)
            return m
        future = rospy.Time.now() + rospy.Duration(2.0)
        cases = [bad(votes=[float('nan')] * 41), bad(votes=[0.1] * 40 + [float('inf')]),
                 bad(votes=[1.5] * 41), bad(votes=[]), bad(min=0.2, max=-0.2),
                 bad(header=rospy.Header(stamp=future)), bad(behavior='stranger')]
        for m in cases:
            self.probe.publish(m)
        s = self.fresh_state(lambda m: behavior(m, 'probe').rejected >= 6, 5, 'six rejections')
        self.assertEqual(behavior(s, 'probe').rejected, 6)
        self.assertEqual(list(behavior(s, 'probe').votes), kept)
        for field in (s.command,) + tuple(s.combined) + tuple(s.smoothed):
            self.assertTrue(math.isfinite(field))

        def counts():
            for _, arr in reversed(self.diag.since(0)):
                for st in arr.status:
                    kv = {v.key: v.value for v in st.values}
                    if kv.get('rejected unknown_behavior stranger') == '1' and \
                            kv.get('behavior probe rejected non_finite') == '2':
                        return kv
            return None
        kv = wait_for(counts, 5, 'rejection counts in /diagnostics')
        for reason in ('out_of_range', 'empty', 'bad_range', 'future_stamp'):
            self.assertEqual(kv['behavior probe rejected %s' % reason], '1', reason)
        self.fresh_state(self.both_active, 5, 'arbiter still running')

    def test_05_one_behavior_stops(self):
        self.assertTrue(self.enable['b'](False).success)
        s = self.fresh_state(lambda m: m.valid and not behavior(m, 'b').active, 5, 'b inactive')
        self.assertGreater(behavior(s, 'b').age, TIMEOUT)
        self.assertLess(behavior(s, 'b').age, TIMEOUT + 0.4)  # one b period + one cycle
        s = self.fresh_state(lambda m: m.valid and not behavior(m, 'b').active, 2, 'b inactive')
        self.assertAlmostEqual(s.command, expected_command([(1.0, gaussian_votes(0.04))]), delta=1e-5)
        c = wait_for(lambda: self.command.last(), 2, 'command')
        self.assertTrue(c.valid and c.speed > 1.0)

    def test_06_both_stop_then_speed_zero_within_a_cycle(self):
        start = time.time()
        self.assertTrue(self.enable['a'](False).success)
        stop = wait_for(lambda: next(((rt, m) for rt, m in self.command.since(start) if m.speed == 0.0), None),
                        5, 'a stop command')
        # When did the last votes expire? From the last state in which a was active.
        active = [(rt, m) for rt, m in self.turn.since(start - 1.0) if behavior(m, 'a').active]
        self.assertTrue(active)
        _, last = active[-1]
        expiry_wall = (last.header.stamp.to_sec() - behavior(last, 'a').age) + TIMEOUT
        delay = stop[0] - expiry_wall
        self.assertLess(delay, CYCLE + 0.05, 'stop came %.3f s after the votes expired' % delay)
        self.assertFalse(stop[1].valid)
        self.assertFalse(self.turn.last().valid)
        for n in ('a', 'b'):
            self.enable[n](True)
        self.fresh_state(self.both_active, 5, 'voting again')
        wait_for(lambda: (self.command.last().speed > 1.0) or None, 5, 'moving again')

    def test_07_estop_forces_speed_zero(self):
        wait_for(lambda: (self.command.last().speed > 1.0) or None, 10, 'moving')
        t0 = time.time()
        self.estop.publish(Bool(True))
        rt, m = wait_for(lambda: next(((rt, m) for rt, m in self.command.since(t0) if m.speed == 0.0), None),
                         2, 'estop stop')
        self.assertLess(rt - t0, CYCLE)
        self.assertFalse(m.valid)
        time.sleep(0.3)  # votes keep coming: the stop must hold, whatever they say
        self.assertTrue(all(m.speed == 0.0 for _, m in self.command.since(rt)))
        self.estop.publish(Bool(False))
        wait_for(lambda: (self.command.last().speed > 1.0) or None, 2, 'released')

    def test_08_dynamic_reconfigure_mode_and_sigma(self):
        import dynamic_reconfigure.client
        client = dynamic_reconfigure.client.Client('turn_arbiter', timeout=10)
        client.update_configuration({'mode': 'average', 'smoothing_sigma': 0.0})
        s = self.fresh_state(lambda m: m.mode == 'average' and self.both_active(m), 5, 'average mode')
        wa, wb = behavior(s, 'a').weight, behavior(s, 'b').weight  # a_heavy, from test_03
        self.assertAlmostEqual(s.command, (wa * 0.04 + wb * -0.1) / (wa + wb), delta=1e-5)
        self.assertEqual(list(s.combined), list(s.smoothed))
        client.update_configuration({'mode': 'damn', 'smoothing_sigma': 0.01, 'rate': 20.0})
        s = self.fresh_state(lambda m: m.mode == 'damn' and self.both_active(m), 5, 'damn mode')
        self.assertAlmostEqual(s.command, expected_command([(wa, gaussian_votes(0.04)), (wb, gaussian_votes(-0.1))]),
                               delta=1e-5)


if __name__ == '__main__':
    rostest.rosrun('damn_arbiter', 'arbiter_nodelets', TestArbiterNodelets)
