#!/usr/bin/env python3
"""rostest: the simulated pan/tilt unit follows commands within rate and joint limits and
publishes joint_states and a tf that agrees with them."""
import math
import subprocess
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState

MAX_PAN_RATE = 1.0
MAX_TILT_RATE = 0.5


class TestPanTiltUnit(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_pan_tilt_unit')
        cls.lock = threading.Lock()
        cls.states = []
        cls.sub = rospy.Subscriber('joint_states', JointState, cls.cb, queue_size=100)
        cls.pub = rospy.Publisher('pan_tilt/command', JointState, queue_size=10)
        cls.buf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buf)
        deadline = time.time() + 20
        while (cls.pub.get_num_connections() == 0 or not cls.states) and time.time() < deadline:
            time.sleep(0.05)

    @classmethod
    def cb(cls, msg):
        with cls.lock:
            cls.states.append(msg)

    def last(self):
        with self.lock:
            return self.states[-1]

    def since(self, t):
        with self.lock:
            return [m for m in self.states if m.header.stamp.to_sec() >= t]

    def command(self, pan, tilt, names=('pan_joint', 'tilt_joint')):
        self.pub.publish(JointState(name=list(names), position=[pan, tilt]))

    def wait_position(self, pan, tilt, timeout=5.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            m = self.last()
            if abs(m.position[0] - pan) < 1e-6 and abs(m.position[1] - tilt) < 1e-6:
                return m
            time.sleep(0.02)
        self.fail('did not reach (%g, %g): %s' % (pan, tilt, self.last().position))

    def test_1_follows_within_rate_limits_and_tf_agrees(self):
        self.assertEqual(self.last().name, ['pan_joint', 'tilt_joint'])
        self.wait_position(0.0, 0.0)
        t0 = rospy.get_time()
        self.command(0.6, 0.4)
        m = self.wait_position(0.6, 0.4)
        # Independent: at the rate limits this takes max(0.6 / 1.0, 0.4 / 0.5) = 0.8 s.
        self.assertGreater(m.header.stamp.to_sec() - t0, 0.8 - 0.05)
        msgs = self.since(t0)
        for a, b in zip(msgs, msgs[1:]):
            dt = (b.header.stamp - a.header.stamp).to_sec()
            if dt <= 0:
                continue
            self.assertLessEqual(abs(b.position[0] - a.position[0]) / dt, MAX_PAN_RATE * 1.001 + 1e-6)
            self.assertLessEqual(abs(b.position[1] - a.position[1]) / dt, MAX_TILT_RATE * 1.001 + 1e-6)
        time.sleep(0.2)
        t = self.buf.lookup_transform('base_link', 'camera_link', rospy.Time(0), rospy.Duration(2.0))
        self.assertAlmostEqual(t.transform.translation.x, 0.2, places=6)
        self.assertAlmostEqual(t.transform.translation.z, 1.5, places=6)
        q = t.transform.rotation
        # Camera +x in base_link from the quaternion vs (cos t cos p, cos t sin p, -sin t).
        x = (1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y + q.w * q.z), 2 * (q.x * q.z - q.w * q.y))
        expected = (math.cos(0.4) * math.cos(0.6), math.cos(0.4) * math.sin(0.6), -math.sin(0.4))
        for a, b in zip(x, expected):
            self.assertAlmostEqual(a, b, places=5)

    def test_2_joint_limits_and_bad_commands(self):
        self.command(5.0, -3.0)
        self.wait_position(1.0, 0.0)
        self.command(0.2, 0.2, names=('wrong', 'tilt_joint'))
        self.command(float('nan'), 0.2)
        time.sleep(0.5)
        self.assertEqual(tuple(self.last().position), (1.0, 0.0))

    def test_3_bad_parameter_stops_it_by_name(self):
        rospy.set_param('/bad_pan_tilt/pan_min', 2.0)
        proc = subprocess.run(['rosrun', 'damn_sim', 'pan_tilt_unit', '__name:=bad_pan_tilt'],
                              capture_output=True, text=True, timeout=30)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn('~pan_min:', proc.stdout + proc.stderr)


if __name__ == '__main__':
    rostest.rosrun('damn_sim', 'pan_tilt_unit_node', TestPanTiltUnit)
