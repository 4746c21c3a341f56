#!/usr/bin/env python3
"""Conformance test any DAMN behavior (C++ or Python) can be run through (rostest node).

Checks, on the behavior's real output in a running system:
  * every VoteArray from ~behavior on damn/<space>/votes has ~spaces[space] votes, all
    finite and in [-1, 1], with min < max;
  * it votes at ~rate Hz (sim or wall time, by header stamps) within ~rate_tolerance;
  * after bad input on each of ~bad_inputs ({topic, type}: every float NaN; for PointCloud2
    also a malformed cloud) it keeps voting, in range, and (if ~diagnostics) counts the bad
    input in its diagnostics.
Parameters: ~behavior (str), ~spaces ({space: count}), ~rate (Hz), ~rate_tolerance (0.25),
~duration (s of votes to collect, 3.0), ~bad_inputs ([]), ~diagnostics (true), ~timeout (60 s).
"""
import math
import struct
import threading
import time
import unittest

import roslib.message
import rospy
import rostest
from damn_msgs.msg import VoteArray
from diagnostic_msgs.msg import DiagnosticArray

NAN = float('nan')


def nan_message(cls):
    """An instance of cls with every float field (recursively) NaN."""
    msg = cls()
    for name, typ in zip(msg.__slots__, msg._slot_types):
        base = typ.split('[')[0]
        if base in ('float32', 'float64'):
            if '[' in typ:  # float64[36] is fixed-size, float32[] variable
                size = typ[typ.index('[') + 1:-1]
                setattr(msg, name, [NAN] * (int(size) if size else 3))
            else:
                setattr(msg, name, NAN)
        elif '/' in base and '[' not in typ:
            sub = roslib.message.get_message_class(base)
            if sub is not None:
                setattr(msg, name, nan_message(sub))
    return msg


def bad_messages(type_name):
    cls = roslib.message.get_message_class(type_name)
    out = [nan_message(cls)]
    if type_name == 'sensor_msgs/PointCloud2':
        from sensor_msgs.msg import PointCloud2, PointField
        fields = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate('xyz')]
        nan_cloud = PointCloud2(height=1, width=100, fields=fields, point_step=12, row_step=1200,
                                data=struct.pack('<300f', *([NAN] * 300)), is_dense=False)
        nan_cloud.header.frame_id = 'base_link'
        short = PointCloud2(height=1, width=1000, fields=fields, point_step=12, row_step=12000, data=b'\0' * 24)
        short.header.frame_id = 'base_link'
        out = [nan_cloud, short]
    if type_name == 'damn_msgs/RoadUnits':
        out[0].valid, out[0].min, out[0].max, out[0].units = True, -0.2, 0.2, [NAN] * 30
    return out


class TestConformance(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('behavior_conformance')
        cls.name = rospy.get_param('~behavior')
        cls.spaces = rospy.get_param('~spaces')
        cls.rate = float(rospy.get_param('~rate'))
        cls.tol = float(rospy.get_param('~rate_tolerance', 0.25))
        cls.duration = float(rospy.get_param('~duration', 3.0))
        cls.bad_inputs = rospy.get_param('~bad_inputs', [])
        cls.check_diag = bool(rospy.get_param('~diagnostics', True))
        cls.timeout = float(rospy.get_param('~timeout', 60.0))
        cls.lock = threading.Lock()
        cls.votes = {s: [] for s in cls.spaces}
        cls.diag = []
        for s in cls.spaces:
            rospy.Subscriber('damn/%s/votes' % s, VoteArray, cls.on_votes, callback_args=s, queue_size=100)
        rospy.Subscriber('/diagnostics', DiagnosticArray, lambda m: cls.diag.append(m), queue_size=50)

    @classmethod
    def on_votes(cls, msg, space):
        if msg.behavior == cls.name:
            with cls.lock:
                cls.votes[space].append((time.time(), msg))

    def collect(self, since_wall, n_min):
        """Votes per space received after since_wall, waiting until each has n_min."""
        deadline = time.time() + self.timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                got = {s: [m for t, m in v if t >= since_wall] for s, v in self.votes.items()}
            if all(len(v) >= n_min for v in got.values()):
                return got
            time.sleep(0.05)
        self.fail('%s: fewer than %d vote messages per space within %.0f s: %s' % (
            self.name, n_min, self.timeout, {s: len(v) for s, v in got.items()}))

    def check_ballots(self, msgs, space):
        for m in msgs:
            self.assertEqual(len(m.votes), self.spaces[space], '%s/%s: wrong number of votes' % (self.name, space))
            self.assertLess(m.min, m.max)
            for v in m.votes:
                self.assertTrue(math.isfinite(v) and -1.0 <= v <= 1.0, '%s/%s: vote %r' % (self.name, space, v))

    def test_1_votes_in_range_on_time(self):
        n = max(3, int(self.rate * self.duration))
        got = self.collect(time.time(), n)
        for space, msgs in got.items():
            self.check_ballots(msgs, space)
            stamps = [m.header.stamp.to_sec() for m in msgs]
            periods = sorted(b - a for a, b in zip(stamps, stamps[1:]))
            measured = 1.0 / periods[len(periods) // 2]  # median period: robust to start-up jitter
            self.assertAlmostEqual(measured, self.rate, delta=self.tol * self.rate,
                                   msg='%s/%s votes at %.2f Hz, expected %.2f' % (self.name, space, measured, self.rate))

    def test_2_survives_bad_input(self):
        pubs = []
        for spec in self.bad_inputs:
            cls = roslib.message.get_message_class(spec['type'])
            pub = rospy.Publisher(spec['topic'], cls, queue_size=10)
            deadline = time.time() + 10
            while pub.get_num_connections() == 0 and time.time() < deadline:
                time.sleep(0.05)
            self.assertGreater(pub.get_num_connections(), 0, 'nobody subscribes to %s' % spec['topic'])
            pubs.append((pub, bad_messages(spec['type'])))
        start = time.time()
        for _ in range(5):
            for pub, msgs in pubs:
                for m in msgs:
                    pub.publish(m)
            time.sleep(0.05)
        got = self.collect(start, max(3, int(self.rate * self.duration / 2)))
        for space, msgs in got.items():
            self.check_ballots(msgs, space)
        if self.check_diag and self.bad_inputs:
            deadline = time.time() + 10
            found = False
            while not found and time.time() < deadline:
                for arr in list(self.diag):
                    for st in arr.status:
                        if st.name.endswith('behavior ' + self.name) and any(
                                kv.key.startswith('bad input') for kv in st.values):
                            found = True
                time.sleep(0.1)
            self.assertTrue(found, '%s: bad input not counted in /diagnostics' % self.name)


if __name__ == '__main__':
    rostest.rosrun('damn_behaviors', 'behavior_conformance', TestConformance)
