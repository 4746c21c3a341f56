#!/usr/bin/env python3
"""rostest: CameraCoverage (what the camera mapped), LookAtFrontier and LookAlongArc as
nodelets: their messages for known inputs, and bad inputs counted in diagnostics without
stopping them. The vehicle stands at the odom origin facing +x."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from damn_msgs.msg import ArbiterState, GroundVotes
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import PointCloud2

from standing_vehicle import cloud, inside, publish_standing, store_diagnostics, wait_for

# The ground seen: x 6 .. 10 m, y -1 .. 1 m, an organized 17 x 9 "image" (rows along x).
GROUND = [[(6.0 + 0.5 * r, -1.0 + 0.25 * c, 0.0) for c in range(9)] for r in range(9)]


def patch_value(v, x, y):
    """The vote of the patch cell containing (x, y), None outside or NaN."""
    if v.patch_width == 0:
        return None
    r = v.patch_resolution
    i = int(round((x - v.patch_origin.x) / r))
    j = int(round((y - v.patch_origin.y) / r))
    if not (0 <= i < v.patch_width and 0 <= j < v.patch_height):
        return None
    val = v.patch_votes[j * v.patch_width + i]
    return None if math.isnan(val) else val


class TestFrontierArcBehaviors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_frontier_arc_behaviors')
        cls.lock = threading.Lock()
        cls.votes = {}
        cls.grid = None
        cls.diag = {}
        cls.arc = {'k': 0.1, 'valid': True}
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.odom = rospy.Publisher('odom', Odometry, queue_size=5)
        cls.points = rospy.Publisher('points', PointCloud2, queue_size=2)
        cls.state = rospy.Publisher('damn/turn/state', ArbiterState, queue_size=5)
        cls.bad_grid = rospy.Publisher('camera/coverage', OccupancyGrid, queue_size=2)
        rospy.Subscriber('damn/field_of_regard/ground_votes', GroundVotes, cls.on_votes, queue_size=20)
        rospy.Subscriber('camera/coverage', OccupancyGrid, cls.on_grid, queue_size=2)
        rospy.Subscriber('/diagnostics', DiagnosticArray, cls.on_diag, queue_size=20)
        deadline = time.time() + 20
        while (cls.points.get_num_connections() == 0 or cls.state.get_num_connections() == 0 or
               cls.odom.get_num_connections() < 3) and time.time() < deadline:
            time.sleep(0.05)
        threading.Thread(target=cls.feed, daemon=True).start()

    @classmethod
    def on_votes(cls, msg):
        with cls.lock:
            cls.votes[msg.behavior] = msg

    @classmethod
    def on_grid(cls, msg):
        if msg.header.frame_id == 'odom':
            with cls.lock:
                cls.grid = msg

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
            with cls.lock:
                k, valid = cls.arc['k'], cls.arc['valid']
            s = ArbiterState()
            s.header.stamp = now
            s.space = 'turn'
            s.command = k
            s.valid = valid
            cls.state.publish(s)
            if i % 4 == 2:
                cls.points.publish(cloud(GROUND, now - rospy.Duration(0.02)))
            i += 1
            time.sleep(0.05)

    def wait_for(self, pred, timeout=15.0):
        return wait_for(self.lock, pred, timeout)

    def test_1_look_along_arc_votes_the_strip_of_the_chosen_arc(self):
        v = self.wait_for(lambda: self.votes.get('look_along_arc'))
        self.assertIsNotNone(v, 'look_along_arc never voted')
        self.assertEqual(v.header.frame_id, 'odom')
        self.assertTrue(v.clear)
        self.assertEqual(len(v.polygons), 1)
        self.assertGreater(v.polygons[0].vote, 0.0)
        poly = v.polygons[0].polygon.points
        k = 0.1
        for s_ in (7.0, 11.0):  # on the arc between min_distance 6 and lookahead 12
            self.assertTrue(inside(poly, math.sin(k * s_) / k, (1 - math.cos(k * s_)) / k), s_)
        self.assertFalse(inside(poly, 11.0, 0.0))  # straight ahead is off a left arc at 11 m
        self.assertFalse(inside(poly, 3.0, 0.0))   # nearer than min_distance
        # An invalid state: one empty clear message withdraws the strip.
        with self.lock:
            self.arc['valid'] = False
        v = self.wait_for(lambda: self.votes.get('look_along_arc') if not self.votes['look_along_arc'].polygons else None)
        self.assertIsNotNone(v, 'no withdrawal after an invalid state')
        self.assertTrue(v.clear)
        with self.lock:
            self.arc['valid'] = True

    def test_2_coverage_and_frontier(self):
        g = self.wait_for(lambda: self.grid)
        self.assertIsNotNone(g, 'no camera/coverage')

        def cell(x, y):
            i = int(math.floor((x - g.info.origin.position.x) / g.info.resolution))
            j = int(math.floor((y - g.info.origin.position.y) / g.info.resolution))
            return g.data[j * g.info.width + i]
        self.assertEqual(cell(8.0, 0.0), 0)    # seen
        self.assertEqual(cell(8.0, 5.0), -1)   # not seen
        self.assertEqual(cell(3.0, 0.0), -1)
        v = self.wait_for(lambda: self.votes.get('look_at_frontier') if self.votes.get('look_at_frontier') and
                          self.votes['look_at_frontier'].patch_width > 0 else None)
        self.assertIsNotNone(v, 'look_at_frontier never voted a patch')
        self.assertEqual(v.header.frame_id, 'odom')
        self.assertGreater(patch_value(v, 8.0, 2.5) or 0.0, 0.0)  # unmapped, next to the seen patch
        self.assertIsNone(patch_value(v, 8.0, 0.0))               # mapped: no vote
        self.assertIsNone(patch_value(v, 8.0, -6.0))              # beyond the band
        self.assertIsNone(patch_value(v, 3.0, 0.0))               # nearer than min_distance

    def test_3_bad_inputs_are_counted_and_survived(self):
        now = rospy.Time.now()
        for _ in range(3):
            self.points.publish(cloud(GROUND, now, short=True))
            g = OccupancyGrid()
            g.header.frame_id = 'map'
            g.header.stamp = now
            g.info.resolution = 0.5
            g.info.width = g.info.height = 2
            g.data = [0, 0, 0, 0]
            self.bad_grid.publish(g)
            s = ArbiterState()
            s.header.stamp = now
            s.valid = True
            s.command = float('nan')
            self.state.publish(s)
            time.sleep(0.1)

        def counted():
            found = {}
            for name, values in self.diag.items():
                for key in values:
                    if key.startswith('bad input'):
                        found[(name, key)] = int(values[key])
            want = [('malformed', 'camera coverage'), ("frame 'map'", 'look_at_frontier'),
                    ('command is NaN', 'look_along_arc')]
            ok = all(any(w[0] in key and w[1] in name and n >= 1 for (name, key), n in found.items()) for w in want)
            return found if ok else None
        found = self.wait_for(counted, timeout=10.0)
        self.assertIsNotNone(found, 'bad inputs not all counted: %s' % self.diag)
        # Still working: fresh votes from both behaviors after the bad inputs.
        with self.lock:
            self.votes.clear()
        self.assertIsNotNone(self.wait_for(lambda: self.votes.get('look_along_arc')))
        self.assertIsNotNone(self.wait_for(lambda: self.votes.get('look_at_frontier')))


if __name__ == '__main__':
    rostest.rosrun('damn_behaviors', 'frontier_arc_behaviors', TestFrontierArcBehaviors)
