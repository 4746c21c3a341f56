#!/usr/bin/env python3
"""Real rviz under Xvfb: the VoteHistogram plugin loads, shows an OK status while a recorded
demo bag plays, changes the histogram region of a screenshot compared with the empty scene,
and reports an error status (drawing nothing) for a state with NaN votes.

Artifacts (test_artifacts/): rviz_vote_histogram.png, rviz_empty.png, rviz.log, the bag."""
import os
import re
import shutil
import subprocess
import sys
import time
import unittest

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.image as mpimg
import rospkg
import rospy
import rostest
from damn_msgs.msg import ArbiterState, BehaviorState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_fixture  # noqa: E402

WIDTH, HEIGHT = 800, 600
# Histogram region of the 800x600 screenshot: the render view (right of the Displays panel).
REGION = (slice(int(HEIGHT * 0.12), int(HEIGHT * 0.93)), slice(int(WIDTH * 0.47), int(WIDTH * 0.97)))


def free_display():
    for n in range(90, 140):
        if not os.path.exists('/tmp/.X11-unix/X%d' % n) and not os.path.exists('/tmp/.X%d-lock' % n):
            return n
    raise RuntimeError('no free X display number')


def wait_for(pred, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if pred():
            return
        time.sleep(0.2)
    raise AssertionError('timed out after %gs waiting for %s' % (timeout, what))


class TestRvizScreenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_rviz_screenshot')
        cls.art = bag_fixture.artifacts_dir()
        cls.tmp = os.path.join(cls.art, 'rviz_test')
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)
        cls.procs = []
        cls.bag = bag_fixture.record_demo_bag(os.path.join(cls.tmp, 'demo.bag'), seconds=3.0)
        # No tf at all: the states (frame_id "" -> Frame property base_link) are in the fixed frame.
        cls.display = free_display()
        cls.env = dict(os.environ, DISPLAY=':%d' % cls.display, LIBGL_ALWAYS_SOFTWARE='1')
        cls.xvfb = cls.start(['Xvfb', ':%d' % cls.display, '-screen', '0', '%dx%dx24' % (WIDTH, HEIGHT), '-nolisten', 'tcp'],
                             'xvfb.log')
        wait_for(lambda: os.path.exists('/tmp/.X11-unix/X%d' % cls.display), 10, 'Xvfb')
        cls.rviz_log = os.path.join(cls.tmp, 'rviz.log')
        config = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'vote_histogram_test.rviz')
        cls.rviz = cls.start(['stdbuf', '-oL', '-eL', 'rviz', '-d', config], 'rviz.log')
        cls.bad_pub = rospy.Publisher('test/bad_state', ArbiterState, queue_size=1, latch=True)

    @classmethod
    def start(cls, cmd, log):
        p = subprocess.Popen(cmd, env=cls.env if hasattr(cls, 'env') else None,
                             stdout=open(os.path.join(cls.tmp, log), 'w'), stderr=subprocess.STDOUT)
        cls.procs.append(p)
        return p

    @classmethod
    def tearDownClass(cls):
        for p in reversed(cls.procs):
            bag_fixture.stop(p, timeout=10)
        for name in ('rviz_vote_histogram.png', 'rviz_empty.png'):
            if os.path.exists(os.path.join(cls.tmp, name)):
                shutil.copy(os.path.join(cls.tmp, name), os.path.join(cls.art, name))

    def log(self):
        with open(self.rviz_log) as f:
            return f.read()

    def screenshot(self, name):
        path = os.path.join(self.tmp, name)
        subprocess.run(['import', '-display', ':%d' % self.display, '-window', 'root', path], check=True, timeout=20)
        img = mpimg.imread(path)[:, :, :3]
        self.assertEqual(img.shape[:2], (HEIGHT, WIDTH))
        return img

    def changed_fraction(self, a, b):
        d = np.abs(a[REGION] - b[REGION]).max(axis=2)
        return float((d > 0.1).mean())

    def test_histogram(self):
        # The plugin loaded (rviz would log "failed to load" and show a FailedDisplay).
        wait_for(lambda: "VoteHistogram 'Turn votes': initialized" in self.log(), 40, 'the plugin to load')
        wait_for(lambda: "VoteHistogram 'Turn votes' status Topic Ok" in self.log(), 10, 'Topic Ok')
        self.assertNotIn('failed to load', self.log())
        # Empty scene: the grid only. Wait until two screenshots agree (rviz has drawn).
        prev = self.screenshot('rviz_empty.png')
        def settled():
            nonlocal prev
            cur = self.screenshot('rviz_empty.png')
            same = self.changed_fraction(prev, cur) == 0.0 and cur[REGION].std() > 0.01
            prev = cur
            return same
        wait_for(settled, 30, 'rviz to draw the empty scene')
        empty = prev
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
