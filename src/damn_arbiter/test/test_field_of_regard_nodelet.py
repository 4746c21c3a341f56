#!/usr/bin/env python3
"""rostest: the FieldOfRegardArbiter nodelet with tf and real vote messages."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from damn_msgs.msg import FieldOfRegardState, GroundPolygon, GroundVotes, PanTiltVotes
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point32, Polygon, TransformStamped
from sensor_msgs.msg import JointState

PAN = (-1.5, 1.5, 31)
TILT = (0.15, 0.95, 11)
H_FOV = 1.0


def inside(poly, x, y):
    """Even-odd point in polygon (independent of the C++ one)."""
    c = False
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[i - 1]
        if (a.y > y) != (b.y > y) and x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x:
            c = not c
    return c


def square(x, y, r, vote):
    return GroundPolygon(polygon=Polygon([Point32(x - r, y - r, 0), Point32(x + r, y - r, 0),
                                          Point32(x + r, y + r, 0), Point32(x - r, y + r, 0)]), vote=vote)


class Latest:
    def __init__(self, topic, cls):
        self.lock = threading.Lock()
        self.msg = None
        self.count = 0
        self.sub = rospy.Subscriber(topic, cls, self.cb, queue_size=10)

    def cb(self, msg):
        with self.lock:
            self.msg = msg
            self.count += 1

    def get(self):
        with self.lock:
            return self.msg


class TestFieldOfRegard(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_field_of_regard')
        cls.pose = (0.0, 0.0, 0.0)
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.running = True
        cls.thread = threading.Thread(target=cls.broadcast, daemon=True)
        cls.thread.start()
        cls.state = Latest('damn/field_of_regard/state', FieldOfRegardState)
        cls.command = Latest('pan_tilt/command', JointState)
        cls.diag = Latest('/diagnostics', DiagnosticArray)
        cls.ground = rospy.Publisher('damn/field_of_regard/ground_votes', GroundVotes, queue_size=10, latch=False)
        cls.direct = rospy.Publisher('damn/field_of_regard/pan_tilt_votes', PanTiltVotes, queue_size=10)
        deadline = time.time() + 20
        while (cls.ground.get_num_connections() == 0 or cls.direct.get_num_connections() == 0
               or cls.state.get() is None) and time.time() < deadline:
            time.sleep(0.05)

    @classmethod
    def broadcast(cls):
        while cls.running and not rospy.is_shutdown():
            x, y, yaw = cls.pose
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id = 'odom'
            t.child_frame_id = 'base_link'
            t.transform.translation.x, t.transform.translation.y = x, y
            t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            cls.tf.sendTransform(t)
            time.sleep(0.02)

    def wait_for(self, cond, timeout=5.0, what='condition'):
        deadline = time.time() + timeout
        while time.time() < deadline:
            s = self.state.get()
            if s is not None and cond(s):
                return s
            time.sleep(0.02)
        self.fail('timed out waiting for %s; last state: valid=%s pan=%s vehicle=%s reason=%s' % (
            what, getattr(s, 'valid', None), getattr(s, 'pan', None), getattr(s, 'vehicle', None),
            getattr(s, 'reason', None)))

    def publish_ground(self, polygons, frame='odom', clear=True):
        m = GroundVotes(behavior='goal', clear=clear, polygons=polygons)
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = frame
        self.ground.publish(m)

    def move(self, x, y, yaw):
        type(self).pose = (x, y, yaw)
        self.wait_for(lambda s: abs(s.vehicle.x - x) < 1e-6 and abs(s.vehicle.y - y) < 1e-6
                      and abs(s.vehicle.theta - yaw) < 1e-6, what='pose %s' % ((x, y, yaw),))

    def behavior(self, s, name):
        return next(b for b in s.behaviors if b.name == name)

    def reset(self):
        self.publish_ground([], clear=True)
        self.wait_for(lambda s: not self.behavior(s, 'goal').active and not self.behavior(s, 'direct').active,
                      what='no active behavior')

    def test_1_ground_votes_stay_in_odom_as_the_vehicle_moves(self):
        self.reset()
        self.move(0.0, 0.0, 0.0)
        s = self.wait_for(lambda s: s.valid is False, what='invalid without votes')
        self.assertEqual(s.reason, 'no fresh votes')
        self.publish_ground([square(4.0, 4.0, 1.0, 1.0)])
        # Goal square at odom (4, 4). From each pose, its bearing and the footprint that must contain it.
        for pose in [(0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (4.0, 8.0, 0.0), (2.0, 8.0, -0.5)]:
            self.move(*pose)
            bearing = math.atan2(4.0 - pose[1], 4.0 - pose[0]) - pose[2]
            bearing = math.atan2(math.sin(bearing), math.cos(bearing))
            expected = max(PAN[0], min(PAN[1], bearing))
            s = self.wait_for(lambda s: s.valid and abs(s.vehicle.x - pose[0]) < 1e-6 and
                              abs(s.pan - expected) < H_FOV / 2, what='pan towards %g at %s' % (expected, pose))
            self.assertTrue(inside(s.chosen_footprint.points, 4.0, 4.0),
                            'pose %s: chosen footprint %s misses the goal' % (pose, s.chosen_footprint.points))
            cmd = self.command.get()
            self.assertEqual(cmd.name, ['pan_joint', 'tilt_joint'])
        self.assertEqual(len(s.footprints), 4 * PAN[2] * TILT[2])
        self.assertEqual(len(s.combined), PAN[2] * TILT[2])

    def test_2_ground_votes_in_base_link_are_transformed_with_tf(self):
        self.reset()
        self.move(4.0, 0.0, math.pi / 2)
        # (3, -3) in base_link, vehicle at (4, 0) facing +y  ->  odom (7, 3).
        self.publish_ground([square(3.0, -3.0, 1.0, 1.0)], frame='base_link')
        s = self.wait_for(lambda s: s.valid and inside(s.chosen_footprint.points, 7.0, 3.0), what='look at odom (7, 3)')
        self.assertLess(s.pan, 0.0)  # to the right of the vehicle
        self.move(7.0, 0.0, math.pi / 2)  # now straight ahead at 3 m: the map did not move with the vehicle
        s = self.wait_for(lambda s: s.valid and abs(s.vehicle.x - 7.0) < 1e-6 and abs(s.pan) < 0.15,
                          what='pan ~0 once the goal is straight ahead')
        self.assertTrue(inside(s.chosen_footprint.points, 7.0, 3.0))

    def test_3_direct_votes_interpolate_and_command_the_unit(self):
        self.reset()
        p0, t0 = -0.53, 0.61
        m = PanTiltVotes(behavior='direct', pan_min=-1.5, pan_max=1.5, pan_count=61,
                         tilt_min=0.15, tilt_max=0.95, tilt_count=21)
        for i in range(61):
            for j in range(21):
                p, t = -1.5 + 3.0 * i / 60, 0.15 + 0.8 * j / 20
                m.votes.append(math.exp(-(p - p0) ** 2 / (2 * 0.3 ** 2) - (t - t0) ** 2 / (2 * 0.2 ** 2)))
        deadline = time.time() + 5
        s = None
        while time.time() < deadline:
            m.header.stamp = rospy.Time.now()
            self.direct.publish(m)
            time.sleep(0.1)
            s = self.state.get()
            if s.valid and self.behavior(s, 'direct').active:
                break
        self.assertTrue(s.valid, s.reason)
        self.assertAlmostEqual(s.pan, p0, delta=0.02)
        self.assertAlmostEqual(s.tilt, t0, delta=0.02)
        deadline = time.time() + 2
        while time.time() < deadline:
            c = self.command.get()
            if abs(c.position[0] - p0) < 0.02 and abs(c.position[1] - t0) < 0.02:
                break
            time.sleep(0.02)
        self.assertAlmostEqual(c.position[0], p0, delta=0.02)
        self.assertAlmostEqual(c.position[1], t0, delta=0.02)

    def test_4_bad_input_is_rejected_and_counted(self):
        self.reset()
        before = self.behavior(self.state.get(), 'goal').rejected
        bad = [GroundVotes(behavior='goal', polygons=[square(1, 1, 1, 2.0)]),                    # out_of_range
               GroundVotes(behavior='goal', polygons=[GroundPolygon(polygon=Polygon([Point32(0, 0, 0)]), vote=1)]),  # bad_polygon
               GroundVotes(behavior='goal', patch_resolution=0.5, patch_width=2, patch_height=2, patch_votes=[1.0]),  # bad_patch
               GroundVotes(behavior='goal', polygons=[square(1, 1, 1, 1.0)])]                    # unknown frame -> transform
        for b in bad:
            b.header.stamp = rospy.Time.now()
            b.header.frame_id = 'odom'
        bad[3].header.frame_id = 'no_such_frame'
        for b in bad:
            self.ground.publish(b)
        self.ground.publish(GroundVotes(behavior='nobody', polygons=[square(1, 1, 1, 1.0)]))
        s = self.wait_for(lambda s: self.behavior(s, 'goal').rejected >= before + 4, what='4 rejections counted')
        self.assertEqual(self.behavior(s, 'goal').rejected, before + 4)
        self.assertFalse(self.behavior(s, 'goal').active)  # nothing of the bad messages was kept
        deadline = time.time() + 5
        keys = {}
        while time.time() < deadline:
            d = self.diag.get()
            st = [x for x in (d.status if d else []) if 'field-of-regard' in x.name]
            keys = {kv.key: kv.value for x in st for kv in x.values}
            if all(k in keys for k in ['behavior goal rejected out_of_range', 'behavior goal rejected bad_polygon',
                                       'behavior goal rejected bad_patch', 'behavior goal rejected transform',
                                       'rejected unknown_behavior nobody']):
                break
            time.sleep(0.1)
        for k in ['out_of_range', 'bad_polygon', 'bad_patch', 'transform']:
            self.assertGreaterEqual(int(keys.get('behavior goal rejected ' + k, '0')), 1, keys)
        self.assertEqual(keys.get('rejected unknown_behavior nobody'), '1')
        self.assertIn('compute mean (us)', keys)

    def test_5_cell_patch_is_looked_at(self):
        self.reset()
        self.move(0.0, 0.0, 0.0)
        # A 4 x 4 patch of 0.5 m cells centred near odom (2.75, -3.75): bearing about -0.94 rad.
        m = GroundVotes(behavior='goal', clear=True, patch_resolution=0.5, patch_width=4, patch_height=4,
                        patch_votes=[1.0] * 16)
        m.patch_origin.x, m.patch_origin.y = 2.0, -4.5
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = 'odom'
        self.ground.publish(m)
        bearing = math.atan2(-3.75, 2.75)
        s = self.wait_for(lambda s: s.valid and abs(s.pan - bearing) < H_FOV / 2 and
                          inside(s.chosen_footprint.points, 2.75, -3.75), what='look at the patch')
        self.assertTrue(self.behavior(s, 'goal').active)


if __name__ == '__main__':
    rostest.rosrun('damn_arbiter', 'field_of_regard_nodelet', TestFieldOfRegard)
