#!/usr/bin/env python3
"""rostest: ObstacleAvoidance with ~geofence: true counts the operating area's boundary
(`geofence`, map frame) as obstacles, with no obstacle in its clouds; a bad polygon is
counted in diagnostics and the last good one stays. The vehicle stands at the origin facing +x."""
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from damn_msgs.msg import VoteArray
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point32, PolygonStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import PointCloud2

from standing_vehicle import cloud, map_is_odom, publish_standing, store_diagnostics, wait_for

# Flat ground only (removed as ground): the clouds show no obstacle.
GROUND = [[(2.0 + 2.0 * r, -4.0 + 2.0 * c, 0.0) for c in range(5)] for r in range(5)]
AREA = [(-20.0, -20.0), (8.0, -20.0), (8.0, 20.0), (-20.0, 20.0)]  # map frame
OPEN_AREA = [(-20.0, -40.0), (40.0, -40.0), (40.0, 40.0), (-20.0, 40.0)]  # nothing within the horizon ahead


def fence(points, frame='map'):
    msg = PolygonStamped()
    msg.header.frame_id = frame
    msg.polygon.points = [Point32(x, y, 0.0) for x, y in points]
    return msg


class TestObstacleAvoidanceFence(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_obstacle_avoidance_fence')
        cls.lock = threading.Lock()
        cls.votes = None
        cls.diag = {}
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.static = tf2_ros.StaticTransformBroadcaster()
        map_is_odom(cls.static)
        cls.odom = rospy.Publisher('odom', Odometry, queue_size=5)
        cls.points = rospy.Publisher('points', PointCloud2, queue_size=2)
        cls.fence = rospy.Publisher('geofence', PolygonStamped, queue_size=2, latch=True)
        rospy.Subscriber('damn/turn/votes', VoteArray, cls.on_votes, queue_size=20)
        rospy.Subscriber('/diagnostics', DiagnosticArray, cls.on_diag, queue_size=20)
        deadline = time.time() + 20
        while (cls.points.get_num_connections() == 0 or cls.fence.get_num_connections() == 0 or
               cls.odom.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.05)
        threading.Thread(target=cls.feed, daemon=True).start()

    @classmethod
    def on_votes(cls, msg):
        if msg.behavior == 'obstacle_avoidance':
            with cls.lock:
                cls.votes = msg

    @classmethod
    def on_diag(cls, msg):
        with cls.lock:
            store_diagnostics(cls.diag, msg)

    @classmethod
    def feed(cls):
        i = 0
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            publish_standing(cls.tf, cls.odom, now)
            if i % 2 == 0:
                cls.points.publish(cloud(GROUND, now - rospy.Duration(0.02)))
            i += 1
            time.sleep(0.05)

    def wait_for(self, pred, timeout=15.0):
        return wait_for(self.lock, pred, timeout)

    def oa_diag(self):
        """The behavior's diagnostic values (the status name carries the manager's prefix)."""
        for name, values in self.diag.items():
            if name.endswith('behavior obstacle_avoidance'):
                return values
        return {}

    @staticmethod
    def straight(v):
        return v.votes[len(v.votes) // 2]  # curvature 0 (a symmetric grid, odd count)

    def test_fence_counts_as_obstacles(self):
        v = self.wait_for(lambda: self.votes)
        self.assertIsNotNone(v, 'obstacle_avoidance never voted')
        self.assertAlmostEqual(v.min, -v.max)
        self.assertEqual(self.straight(v), 1.0, 'no fence yet: straight ahead is clear')
        # The area ends 8 m ahead, about 4 m beyond the front bumper (3.75 m): the straight arc
        # is short of clear_distance (8 m), but the vehicle is not stuck (it does not back up).
        self.fence.publish(fence(AREA))
        v = self.wait_for(lambda: self.votes if self.straight(self.votes) < 0.5 else None)
        self.assertIsNotNone(v, 'the fence 8 m ahead never lowered the straight arc: %s' % list(self.votes.votes))
        self.assertLess(self.straight(v), max(v.votes), 'turning away from the fence is no better than straight on')
        n = self.wait_for(lambda: int(self.oa_diag().get('geofence points', '0')))
        self.assertIsNotNone(n, 'no geofence points in diagnostics: %s' % self.oa_diag())
        self.assertEqual(self.oa_diag().get('backing up'), 'False')

        # Bad polygons (NaN, wrong frame) are counted and ignored: the fence stays (taking the
        # second would clear the straight arc).
        for bad, reason in ((fence([(float('nan'), 0.0), (1.0, 0.0), (0.0, 1.0)]), 'NaN'),
                            (fence(OPEN_AREA, frame='odom'), "frame 'odom'")):
            self.fence.publish(bad)
            counted = self.wait_for(lambda: [k for k in self.oa_diag() if k.startswith('bad input geofence') and reason in k],
                                    timeout=10.0)
            self.assertIsNotNone(counted, 'bad polygon (%s) not counted: %s' % (reason, self.oa_diag()))
        with self.lock:
            type(self).votes = None  # the class attribute the callback writes
        v = self.wait_for(lambda: self.votes)
        self.assertIsNotNone(v, 'obstacle_avoidance stopped voting after the bad polygons')
        self.assertLess(self.straight(v), 0.5, 'the good fence was dropped: %s %s' % (list(v.votes), self.oa_diag()))


if __name__ == '__main__':
    rostest.rosrun('damn_behaviors', 'obstacle_avoidance_fence', TestObstacleAvoidanceFence)
