#!/usr/bin/env python3
"""Real rviz under Xvfb on a coupled (turn x speed) arbiter's state (test/coupled_test.rviz): the
VoteHistogram draws the heat-map fan with the chosen arc and speed marker in its command colour
(magenta) on the side the command turns to, with status Ok; malformed states (a NaN vote, three
axes) give an Error status and nothing of them is drawn; the Votes panel (space drive) paints
the fused grid as an image with the command's white cross-hair where it logs it (the cells
around it green: the peak), and after a NaN state shows its error and no grid.

Artifacts (test_artifacts/): rviz_coupled.png, rviz_coupled_empty.png, rviz_coupled_error.png,
coupled_rviz_test/ (rviz log)."""
import math
import os
import re
import shutil
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from damn_msgs.msg import ArbiterState, BehaviorState, VoteAxis

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_fixture  # noqa: E402
from rviz_fixture import RvizUnderXvfb, changed_fraction, wait_for  # noqa: E402

WIDTH, HEIGHT = 800, 600
# The render view (right of the panel's dock, x 458..785) and the panel's grid image.
VIEW = (slice(70, 565), slice(470, 780))
CHART = (slice(180, 420), slice(50, 415))
N_TURN, N_SPEED = 81, 61
PEAK = (60, 40)  # turn 0.1 1/m (left), speed 3.0 m/s
ARTIFACTS = ('rviz_coupled.png', 'rviz_coupled_empty.png', 'rviz_coupled_error.png')


def coupled_state(nan=False, axes=2):
    """81 x 61 votes, one broad peak at PEAK; pair (0, 0) vetoed."""
    s = ArbiterState(space='drive', mode='damn', min=-0.2, max=0.2)
    s.axes = [VoteAxis('turn', -0.2, 0.2, N_TURN), VoteAxis('speed', -1.0, 5.0, N_SPEED)]
    if axes == 3:
        s.axes.append(VoteAxis('pan', 0.0, 1.0, 2))
    votes = [2.0 * math.exp(-((i - PEAK[0]) / 15.0) ** 2 - ((j - PEAK[1]) / 15.0) ** 2) - 1.0
             for i in range(N_TURN) for j in range(N_SPEED)]
    s.combined = votes
    s.smoothed = list(votes)
    s.vetoed = [0] * len(votes)
    s.vetoed[0] = 1
    if nan:
        s.smoothed[5] = float('nan')
    s.behaviors = [BehaviorState(name='obstacle_avoidance', weight=0.75, active=True, age=0.05, votes=votes)]
    s.valid, s.peak_index = True, PEAK[0] * N_SPEED + PEAK[1]
    s.commands = [-0.2 + 0.4 * PEAK[0] / (N_TURN - 1), -1.0 + 6.0 * PEAK[1] / (N_SPEED - 1)]
    s.command = s.commands[0]
    return s


def mask(img, rgb, tol=0.25):
    return (np.abs(img - np.array(rgb)).max(axis=2) < tol)


def coloured(img):
    """Pixels of a saturated colour: the palette's red and green, the commands' magenta and cyan
    (the background, rviz's grid and the panel are grey or white). Unlike a difference with the
    empty screenshot, this does not see the dock widening once the panel has rows."""
    return img.max(axis=2) - img.min(axis=2) > 0.3


class TestCoupledRviz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_coupled_rviz')
        cls.art = bag_fixture.artifacts_dir()
        cls.tmp = os.path.join(cls.art, 'coupled_rviz_test')
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)
        # No tf: the states (frame_id "" -> Frame property base_link) are in the fixed frame.
        config = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'coupled_test.rviz')
        cls.x = RvizUnderXvfb(cls.tmp, config, WIDTH, HEIGHT)
        cls.pub = rospy.Publisher('damn/drive/state', ArbiterState, queue_size=1)
        cls.bad = rospy.Publisher('test/bad_coupled_state', ArbiterState, queue_size=1)
        cls.three = rospy.Publisher('test/three_axes_state', ArbiterState, queue_size=1)
        cls.state = None  # what the 10 Hz publisher sends on damn/drive/state (None: nothing)
        cls.stop_publishing = threading.Event()
        cls.thread = threading.Thread(target=cls.publish_loop, daemon=True)
        cls.thread.start()

    @classmethod
    def publish_loop(cls):
        rate = rospy.Rate(10)
        while not cls.stop_publishing.is_set() and not rospy.is_shutdown():
            s = cls.state
            if s is not None:
                s.header.stamp = rospy.Time.now()
                cls.pub.publish(s)
                cls.bad.publish(coupled_state(nan=True))
                cls.three.publish(coupled_state(axes=3))
            rate.sleep()

    @classmethod
    def tearDownClass(cls):
        cls.stop_publishing.set()
        cls.x.stop()
        for name in ARTIFACTS:
            if os.path.exists(os.path.join(cls.tmp, name)):
                shutil.copy(os.path.join(cls.tmp, name), os.path.join(cls.art, name))

    def test_coupled_state(self):
        log = self.x.log
        wait_for(lambda: "VoteHistogram 'Coupled': initialized" in log(), 40, 'the display to load')
        wait_for(lambda: "VotesPanel 'Votes': loaded (space drive, max weight 1)" in log(), 10, 'the panel config')
        self.assertNotIn('failed to load', log())
        self.assertNotIn('PluginlibFactory', log())
        empty = self.x.settled_screenshot('rviz_coupled_empty.png', VIEW)
        # rviz subscribes (one connection per topic for the panel and the display): then publish.
        wait_for(lambda: self.pub.get_num_connections() >= 1 and self.bad.get_num_connections() >= 1 and
                 self.three.get_num_connections() >= 1, 20, 'rviz to subscribe')
        type(self).state = coupled_state()

        # The display: status Ok, then the fan, the chosen arc and marker in magenta.
        wait_for(lambda: "VoteHistogram 'Coupled' status Message Ok" in log(), 20, 'the coupled state')
        self.assertIn("VoteHistogram 'Coupled' status Message Ok: space 'drive', 81 x 61 options (turn x speed), "
                      "1 behaviors", log())
        self.assertIn("VoteHistogram 'Coupled' status Command Ok: k=0.1000 1/m, v=3.00 m/s", log())
        frac = [0.0]

        def drawn():
            frac[0] = changed_fraction(empty, self.x.screenshot('rviz_coupled.png'), VIEW)
            return frac[0] > 0.05
        wait_for(drawn, 20, 'the fan to appear (changed fraction %.4f)' % frac[0])
        print('render view: %.1f %% of pixels differ from the empty scene' % (100 * frac[0]))

        # Malformed states: Error, never Ok, and nothing of them (their cyan command) drawn.
        wait_for(lambda: "'Bad state' status Message Error" in log() and "'Three axes' status Message Error" in log(),
                 10, 'the malformed states to be rejected')
        self.assertIn("VoteHistogram 'Bad state' status Message Error: smoothed contains NaN or Inf", log())
        self.assertIn("VoteHistogram 'Three axes' status Message Error: coupled state with 3 axes: only 2 "
                      "(turn x speed) can be drawn", log())
        self.assertNotIn("'Bad state' status Message Ok", log())
        self.assertNotIn("'Three axes' status Message Ok", log())

        # The panel: the grid image, the cross-hair where the panel says it marked the command.
        wait_for(lambda: "VotesPanel 'Votes' ok: space drive, 81 x 61 options (turn x speed), 1 behaviors" in log(),
                 10, 'the panel to show the grid')
        wait_for(lambda: "VotesPanel 'Votes': command marked at screen" in log(), 15, 'the marker log line')
        m = re.search(r"VotesPanel 'Votes': paint time ([0-9.]+) ms mean, ([0-9.]+) ms max over (\d+) paints", log())
        print('panel paint time: %s ms mean, %s ms max over %s paints' % m.groups())
        m = re.search(r"VotesPanel 'Votes': command marked at screen \((\d+), (\d+)\)", log())
        cx, cy = int(m.group(1)), int(m.group(2))
        shot = self.x.screenshot('rviz_coupled.png')
        chart = changed_fraction(empty, shot, CHART)
        print('chart region: %.1f %% of pixels differ from the empty panel; command at (%d, %d)' % (100 * chart, cx, cy))
        self.assertGreater(chart, 0.30, 'the panel did not paint the grid')
        self.assertTrue(mask(shot[cy - 1:cy + 2, cx - 1:cx + 2], (1, 1, 1), 0.1).any(), 'no white cross-hair there')
        # Around it (off the cross-hair and the ring) the peak's cells: green.
        for dx, dy in ((-12, -12), (12, -12), (-12, 12), (12, 12)):
            r, g, b = shot[cy + dy, cx + dx]
            self.assertGreater(g, r + 0.2, 'not green at (%d, %d): %s' % (cx + dx, cy + dy, shot[cy + dy, cx + dx]))

        # The display's command colour: there, on the side the command turns to (left = +y
        # = screen left from above), and nothing of the bad displays (cyan).
        view = shot[VIEW]
        magenta, cyan = mask(view, (1, 0, 1)), mask(view, (0, 1, 1))
        fan = coloured(view)
        ys, xs = np.nonzero(magenta)
        fys, fxs = np.nonzero(fan)
        print('magenta (command) pixels: %d at x %.0f, the fan centred at x %.0f; cyan: %d' %
              (len(xs), xs.mean() if len(xs) else -1, fxs.mean(), cyan.sum()))
        self.assertGreater(len(xs), 100)
        self.assertLess(xs.mean(), fxs.mean() - 10, 'the chosen arc is not on the left')
        self.assertEqual(int(cyan.sum()), 0)

        # A NaN state on the same topic: the display draws nothing, the panel shows its error.
        type(self).state = coupled_state(nan=True)
        wait_for(lambda: "VotesPanel 'Votes' error: smoothed contains NaN or Inf" in log(), 10, 'the panel error')
        wait_for(lambda: "VoteHistogram 'Coupled' status Message Error: smoothed contains NaN or Inf" in log(), 10,
                 'the display error')

        left = [0, 0]

        def cleared():
            s = self.x.screenshot('rviz_coupled_error.png')
            left[:] = [int(coloured(s[VIEW]).sum()), int(coloured(s[CHART]).sum())]
            return left == [0, 0]
        wait_for(cleared, 10, 'the fan and the grid to disappear (coloured pixels left: view, chart %s)' % left)


if __name__ == '__main__':
    rostest.rosrun('damn_rviz', 'test_coupled_rviz', TestCoupledRviz)
