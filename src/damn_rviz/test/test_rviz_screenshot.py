#!/usr/bin/env python3
"""Real rviz under Xvfb: the VoteHistogram plugin loads, shows an OK status while a recorded
demo bag plays, changes the histogram region of a screenshot compared with the empty scene,
and reports an error status (drawing nothing) for a state with NaN votes.

Artifacts (test_artifacts/): rviz_vote_histogram.png, rviz_empty.png, rviz.log, the bag."""
import os
import re
import shutil
import sys
import time
import unittest

import rospy
import rostest
from damn_msgs.msg import ArbiterState, BehaviorState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_fixture  # noqa: E402
from rviz_fixture import RvizUnderXvfb, changed_fraction, wait_for  # noqa: E402

WIDTH, HEIGHT = 800, 600
# Histogram region of the 800x600 screenshot: the render view (right of the Displays panel).
REGION = (slice(int(HEIGHT * 0.12), int(HEIGHT * 0.93)), slice(int(WIDTH * 0.47), int(WIDTH * 0.97)))


class TestRvizScreenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_rviz_screenshot')
        cls.art = bag_fixture.artifacts_dir()
        cls.tmp = os.path.join(cls.art, 'rviz_test')
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)
        cls.bag = bag_fixture.record_demo_bag(os.path.join(cls.tmp, 'demo.bag'), seconds=3.0)
        # No tf at all: the states (frame_id "" -> Frame property base_link) are in the fixed frame.
        config = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'vote_histogram_test.rviz')
        cls.x = RvizUnderXvfb(cls.tmp, config, WIDTH, HEIGHT)
        cls.rviz_log = cls.x.rviz_log
        cls.bad_pub = rospy.Publisher('test/bad_state', ArbiterState, queue_size=1, latch=True)

    @classmethod
    def start(cls, cmd, log):
        return cls.x.start(cmd, log)

    @classmethod
    def tearDownClass(cls):
        cls.x.stop()
        for name in ('rviz_vote_histogram.png', 'rviz_empty.png'):
            if os.path.exists(os.path.join(cls.tmp, name)):
                shutil.copy(os.path.join(cls.tmp, name), os.path.join(cls.art, name))

    def log(self):
        return self.x.log()

    def screenshot(self, name):
        return self.x.screenshot(name)

    def changed_fraction(self, a, b):
        return changed_fraction(a, b, REGION)

    def test_histogram(self):
        # The plugin loaded (rviz would log "failed to load" and show a FailedDisplay).
        wait_for(lambda: "VoteHistogram 'Turn votes': initialized" in self.log(), 40, 'the plugin to load')
        wait_for(lambda: "VoteHistogram 'Turn votes' status Topic Ok" in self.log(), 10, 'Topic Ok')
        self.assertNotIn('failed to load', self.log())
        # Empty scene: the grid only. Wait until two screenshots agree (rviz has drawn).
        empty = self.x.settled_screenshot('rviz_empty.png', REGION)
        self.assertNotIn("'Turn votes' status Message", self.log())

        play = self.start(['rosbag', 'play', '-q', '--loop', self.bag], 'play.log')
        wait_for(lambda: "VoteHistogram 'Turn votes' status Message Ok" in self.log(), 30, 'Message Ok')
        wait_for(lambda: "VoteHistogram 'Turn votes' status Command Ok" in self.log(), 10, 'Command Ok')
        frac = [0.0]
        def drawn():
            frac[0] = self.changed_fraction(empty, self.screenshot('rviz_vote_histogram.png'))
            return frac[0] > 0.03
        wait_for(drawn, 30, 'the histogram to appear (changed fraction %.4f)' % frac[0])
        print('histogram region: %.1f %% of pixels differ from the empty scene' % (100 * frac[0]))
        self.assertGreater(frac[0], 0.03)
        bag_fixture.stop(play)
        log = self.log()
        # Errors of any status, or warnings other than the data's own invalid cycles (the
        # bag may start before the first votes: "no valid command: no fresh votes").
        m = re.findall(r"VoteHistogram 'Turn votes' status (.+?) (Warn|Error): ([^\x1b\n]*)", log)
        bad = [x for x in m if x[1] == 'Error' or (x[0] != 'Command' and not x[0].startswith('Transform'))]
        self.assertEqual(bad, [], 'Turn votes warned or failed')

    def test_nan_state_is_an_error_status(self):
        wait_for(lambda: "VoteHistogram 'Bad votes' status Topic Ok" in self.log(), 40, 'Bad votes Topic Ok')
        s = ArbiterState()
        s.header.stamp = rospy.Time.now()
        s.space = 'turn'
        s.min, s.max = -0.2, 0.2
        s.combined = [0.0, float('nan'), 0.5]
        s.smoothed = [0.0, 0.1, 0.5]
        s.valid = True
        s.peak_index = 2
        s.command = 0.2
        s.behaviors = [BehaviorState(name='b', weight=1.0, active=True, votes=[0.0, 0.0, 0.0])]
        deadline = time.time() + 30
        while time.time() < deadline and "'Bad votes' status Message Error" not in self.log():
            s.header.stamp = rospy.Time.now()
            self.bad_pub.publish(s)
            time.sleep(0.3)
        self.assertIn("VoteHistogram 'Bad votes' status Message Error: combined contains NaN or Inf", self.log())
        self.assertNotIn("'Bad votes' status Message Ok", self.log())


if __name__ == '__main__':
    rostest.rosrun('damn_rviz', 'test_rviz_screenshot', TestRvizScreenshot)
