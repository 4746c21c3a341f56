#!/usr/bin/env python3
"""rostest: sim_node's depth camera. The test plays the pan/tilt unit (joint_states at 50 Hz,
stamped with sim time); the vehicle stands at the origin of box_ahead (box face at x = 14,
cylinder of radius 1 at (0, 20)), the camera at the default mount (0, 0, 1.5). Pan 0 sees
the box at 14 m, pan +pi/2 the cylinder at 19 m; the cloud is organized 64 x 48 in
camera_link at 5 Hz, stamped with the joint_states it was cast for; NaN joint_states are
ignored and without fresh ones no frames come."""
import math
import struct
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState, PointCloud2


class TestSimCamera(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_camera')
        cls.lock = threading.Lock()
        cls.clouds = []
        cls.joints = [0.0, 0.0]
        cls.state = {'publishing': True}
        cls.sent = []  # stamps of the joint_states sent
        cls.pub = rospy.Publisher('joint_states', JointState, queue_size=10)
        cls.sub = rospy.Subscriber('camera/points', PointCloud2, cls.on_cloud, queue_size=10)
        deadline = time.time() + 20
        while (cls.pub.get_num_connections() == 0 or cls.sub.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.05)
        cls.timer = rospy.Timer(rospy.Duration(0.02), cls.on_timer)

    @classmethod
    def on_timer(cls, _):
        with cls.lock:
            if not cls.state['publishing']:
                return
            pan, tilt = cls.joints
        js = JointState(name=['pan_joint', 'tilt_joint'], position=[pan, tilt])
        js.header.stamp = rospy.Time.now()
        cls.pub.publish(js)
        with cls.lock:
            cls.sent.append(js.header.stamp.to_sec())

    @classmethod
    def on_cloud(cls, msg):
        with cls.lock:
            cls.clouds.append(msg)

    def set_joints(self, pan, tilt):
        with self.lock:
            self.joints[:] = [pan, tilt]  # in place: the callbacks hold the class's lists
            del self.clouds[:]

    def wait_clouds(self, n, timeout=20.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if len(self.clouds) >= n:
                    return list(self.clouds)
            time.sleep(0.05)
        self.fail('fewer than %d clouds in %g s' % (n, timeout))

    @staticmethod
    def centre(msg):
        r, c = msg.height // 2, msg.width // 2
        off = r * msg.row_step + c * msg.point_step
        return struct.unpack_from('<fff', bytes(msg.data), off)

    def test_1_organized_cloud_in_camera_link_at_rate(self):
        self.set_joints(0.0, 0.0)
        clouds = self.wait_clouds(6)
        m = clouds[-1]
        self.assertEqual(m.header.frame_id, 'camera_link')
        self.assertEqual((m.width, m.height, m.point_step), (64, 48, 12))
        self.assertEqual([f.name for f in m.fields], ['x', 'y', 'z'])
        self.assertFalse(m.is_dense)
        dts = [(b.header.stamp - a.header.stamp).to_sec() for a, b in zip(clouds[1:], clouds[2:])]
        for dt in dts:
            self.assertAlmostEqual(dt, 0.2, delta=0.03)
        with self.lock:
            sent = set(round(t, 3) for t in self.sent)
        self.assertIn(round(m.header.stamp.to_sec(), 3), sent)  # stamped with a joint_states stamp

    def test_2_pan_turns_the_hits(self):
        self.set_joints(0.0, 0.0)
        x, y, z = self.centre(self.wait_clouds(3)[-1])
        self.assertAlmostEqual(x, 14.0, delta=0.01)  # the box face, straight ahead
        self.set_joints(math.pi / 2, 0.0)
        x, y, z = self.centre(self.wait_clouds(3)[-1])
        self.assertAlmostEqual(x, 19.0, delta=0.15)  # the cylinder on the left
        self.set_joints(-math.pi / 2, 0.0)
        x, y, z = self.centre(self.wait_clouds(3)[-1])
        self.assertTrue(math.isnan(x))  # nothing on the right within 25 m, level: no ground

    def test_3_bad_or_stale_joint_states_give_no_frames(self):
        with self.lock:
            self.state['publishing'] = False
        bad = JointState(name=['pan_joint', 'tilt_joint'], position=[float('nan'), 0.0])
        t_end = time.time() + 3.0
        while time.time() < t_end:  # 1.5 s of sim time at real_time_factor 2: beyond max_joint_age
            bad.header.stamp = rospy.Time.now()
            self.pub.publish(bad)
            time.sleep(0.02)
        with self.lock:
            del self.clouds[:]
        time.sleep(1.5)
        with self.lock:
            n = len(self.clouds)
            self.state['publishing'] = True
        self.assertEqual(n, 0)
        self.set_joints(0.0, 0.0)
        self.wait_clouds(2)  # and it recovers


if __name__ == '__main__':
    rostest.rosrun('damn_sim', 'sim_camera', TestSimCamera)
