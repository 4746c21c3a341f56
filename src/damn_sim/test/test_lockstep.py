#!/usr/bin/env python3
"""rostest: sim_node's lockstep. With max_command_lag 0.2 s and real_time_factor 0, sim time
stops 0.2 s after the last damn/command, moves on by about that much after each new one
(made, by its stamp, no earlier than 0.2 s before), and runs free again once no command has
come for command_wait_timeout (2 wall s). Sleeps are
wall time on purpose: sim time is what is being measured."""
import threading
import time
import unittest

import rospy
import rostest
from damn_msgs.msg import Command
from rosgraph_msgs.msg import Clock


class TestLockstep(unittest.TestCase):
    def setUp(self):
        rospy.init_node('test_lockstep')
        self.lock = threading.Lock()
        self.clock = None
        self.sub = rospy.Subscriber('/clock', Clock, self.on_clock, queue_size=100)
        self.pub = rospy.Publisher('damn/command', Command, queue_size=1)
        deadline = time.time() + 20
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreater(self.pub.get_num_connections(), 0, 'sim_node never subscribed to damn/command')

    def on_clock(self, msg):
        with self.lock:
            self.clock = msg.clock.to_sec()

    def now(self):
        with self.lock:
            return self.clock

    def send(self, stamp=None):
        c = Command(curvature=0.0, speed=1.0, valid=True)
        if stamp is not None:
            c.header.stamp = rospy.Time.from_sec(stamp)
        self.pub.publish(c)

    def wait_clock(self):
        deadline = time.time() + 10
        while self.now() is None and time.time() < deadline:
            time.sleep(0.01)
        self.assertIsNotNone(self.now(), 'no /clock')

    def test_a_stale_command_does_not_release_sim_time(self):
        # Lockstep counts a command by when it was made (its stamp): a backlog of old commands
        # from a starved control loop does not let sim time run on, a fresh one does.
        self.wait_clock()
        self.send()
        time.sleep(1.0)
        held = self.now()
        self.send(stamp=held - 2.0)
        time.sleep(0.5)
        self.assertAlmostEqual(self.now(), held, delta=1e-6, msg='sim time moved on for a command made 2 s ago')
        self.send(stamp=held)
        time.sleep(0.5)
        self.assertGreater(self.now() - held, 0.1, 'a command stamped at sim time did not release it')

    def test_sim_time_waits_for_commands(self):
        self.wait_clock()
        self.send()
        time.sleep(1.0)
        held = self.now()
        time.sleep(0.5)
        self.assertAlmostEqual(self.now(), held, delta=1e-6, msg='sim time moved without a command')
        # A new command: sim time moves on by about max_command_lag, then waits again.
        self.send()
        time.sleep(0.5)
        after = self.now()
        self.assertGreater(after - held, 0.1)
        self.assertLess(after - held, 0.35)
        # No command for longer than command_wait_timeout: sim time runs free (factor 0).
        time.sleep(3.0)
        self.assertGreater(self.now() - after, 5.0, 'sim time still held after command_wait_timeout')


if __name__ == '__main__':
    rostest.rosrun('damn_sim', 'lockstep', TestLockstep)
