#!/usr/bin/env python3
"""Real rviz under Xvfb: the FieldOfRegard display loads, shows status Ok while synthetic
damn_msgs/FieldOfRegardState messages arrive, changes the render view compared with the empty
scene, and reports an Error status (drawing nothing) for a state with a NaN vote.

Artifacts (test_artifacts/): rviz_field_of_regard.png, field_of_regard_rviz_test/ (rviz log)."""
import math
import os
import shutil
import sys
import unittest

import rospy
import rostest
import tf2_ros
from damn_msgs.msg import FieldOfRegardState
from geometry_msgs.msg import Point32, TransformStamped

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_fixture  # noqa: E402
from rviz_fixture import RvizUnderXvfb, changed_fraction, wait_for  # noqa: E402

WIDTH, HEIGHT = 800, 600
REGION = (slice(int(HEIGHT * 0.12), int(HEIGHT * 0.93)), slice(int(WIDTH * 0.47), int(WIDTH * 0.97)))


def state(nan=False):
    """A 5 pan x 2 tilt state: trapezoid footprints fanning out ahead, the best at pan index 3."""
    s = FieldOfRegardState()
    s.header.stamp = rospy.Time.now()
    s.header.frame_id = 'odom'
    s.base_frame = 'base_link'
    s.pan_min, s.pan_max, s.pan_count = -1.0, 1.0, 5
    s.tilt_min, s.tilt_max, s.tilt_count = 0.3, 0.6, 2
    for i in range(5):
        pan = -1.0 + 0.5 * i
        for j in range(2):
            near, far = (3.0, 8.0) if j == 0 else (2.0, 5.0)
            for r, a in ((near, pan - 0.25), (near, pan + 0.25), (far, pan + 0.4), (far, pan - 0.4)):
                s.footprints.append(Point32(r * math.cos(a), r * math.sin(a), 0.0))
            v = math.exp(-((i - 3) ** 2)) - 0.2 * j
            s.combined.append(v)
            s.smoothed.append(v)
    s.vetoed = [0] * 10
    if nan:
        s.smoothed[4] = float('nan')
    s.peak_index = 6
    s.pan, s.tilt, s.valid = 0.5, 0.3, True
    s.chosen_footprint.points = [s.footprints[4 * 6 + k] for k in range(4)]
    return s


class TestFieldOfRegardRviz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_field_of_regard_rviz')
        cls.art = bag_fixture.artifacts_dir()
        cls.tmp = os.path.join(cls.art, 'field_of_regard_rviz_test')
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)
        # The fixed frame odom must exist in tf for the display's tf filter.
        cls.static = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = 'odom'
        t.child_frame_id = 'base_link'
        t.transform.rotation.w = 1.0
        cls.static.sendTransform(t)
        config = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'field_of_regard_test.rviz')
        cls.x = RvizUnderXvfb(cls.tmp, config, WIDTH, HEIGHT)
        cls.pub = rospy.Publisher('damn/field_of_regard/state', FieldOfRegardState, queue_size=1)
        cls.bad = rospy.Publisher('test/bad_for_state', FieldOfRegardState, queue_size=1)

    @classmethod
    def tearDownClass(cls):
        cls.x.stop()
        path = os.path.join(cls.tmp, 'rviz_field_of_regard.png')
        if os.path.exists(path):
            shutil.copy(path, os.path.join(cls.art, 'rviz_field_of_regard.png'))

    def test_draws_and_rejects_nan(self):
        log = self.x.log
        wait_for(lambda: "FieldOfRegard 'Field of regard': initialized" in log(), 40, 'the plugin to load')
        self.assertNotIn('failed to load', log())
        empty = self.x.settled_screenshot('rviz_field_of_regard_empty.png', REGION)
        frac = [0.0]

        def drawn():
            self.pub.publish(state())
            self.bad.publish(state(nan=True))
            rospy.sleep(0.3)
            if "'Field of regard' status Message Ok" not in log():
                return False
            frac[0] = changed_fraction(empty, self.x.screenshot('rviz_field_of_regard.png'), REGION)
            return frac[0] > 0.03
        wait_for(drawn, 40, 'the footprints to appear (changed fraction %.4f)' % frac[0])
        print('render view: %.1f %% of pixels differ from the empty scene' % (100 * frac[0]))
        self.assertIn("FieldOfRegard 'Field of regard' status Command Ok: pan 0.50 rad, tilt 0.30 rad", log())
        wait_for(lambda: "'Bad state' status Message Error" in log(), 10, 'the NaN state to be rejected')
        self.assertIn("FieldOfRegard 'Bad state' status Message Error: a vote is NaN or Inf", log())
        self.assertNotIn("'Bad state' status Message Ok", log())
        self.assertNotIn("'Field of regard' status Message Error", log())


if __name__ == '__main__':
    rostest.rosrun('damn_rviz', 'test_field_of_regard_rviz', TestFieldOfRegardRviz)
