#!/usr/bin/env python3
"""launch/record.launch records the DAMN topics of the running demo; launch/replay.launch
plays that bag back with sim time (the states reappear, /clock runs); the rviz configs load
only display and panel classes that exist; figure2.rviz and demo.rviz have the Votes panel."""
import glob
import os
import shutil
import subprocess
import sys
import unittest

import rosbag
import rospkg
import rospy
import rostest
import yaml
from damn_msgs.msg import ArbiterState
from rosgraph_msgs.msg import Clock

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_fixture  # noqa: E402


class TestLaunchFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_launch_files')
        cls.dir = os.path.join(bag_fixture.artifacts_dir(), 'launch_files_test')
        shutil.rmtree(cls.dir, ignore_errors=True)
        os.makedirs(cls.dir)
        cls.launch = os.path.join(bag_fixture.workspace_root(), 'launch')

    def test_record_then_replay(self):
        bag = os.path.join(self.dir, 'recorded.bag')
        demo = bag_fixture.start_demo(os.path.join(self.dir, 'demo.log'))
        try:
            rec = subprocess.run(['roslaunch', os.path.join(self.launch, 'record.launch'), 'bag:=' + bag,
                                  'duration:=3', 'required:=true'], capture_output=True, text=True, timeout=60)
        finally:
            bag_fixture.stop(demo)
        self.assertTrue(os.path.exists(bag), rec.stdout + rec.stderr)
        with rosbag.Bag(bag) as b:
            topics = b.get_type_and_topic_info().topics
        for t in ('/damn/turn/state', '/damn/turn/votes', '/damn/speed/state', '/damn/speed/votes', '/damn/command'):
            self.assertIn(t, topics)
        self.assertGreaterEqual(topics['/damn/turn/state'].message_count, 20)
        self.assertNotIn('/rosout', topics)

        play = subprocess.Popen(['roslaunch', os.path.join(self.launch, 'replay.launch'), 'bag:=' + bag, 'rviz:=false',
                                 'required:=true'], stdout=open(os.path.join(self.dir, 'replay.log'), 'w'),
                                stderr=subprocess.STDOUT)
        try:
            clock = rospy.wait_for_message('/clock', Clock, timeout=30.0)
            state = rospy.wait_for_message('damn/turn/state', ArbiterState, timeout=10.0)
            self.assertGreater(clock.clock.to_sec(), 0.0)
            self.assertTrue(state.valid)
            self.assertEqual(rospy.get_param('/use_sim_time'), True)
            play.wait(30)
        finally:
            bag_fixture.stop(play)
        self.assertEqual(play.returncode, 0)

    def test_figure2_and_demo_configs_have_the_votes_panel(self):
        for name in ('figure2.rviz', 'demo.rviz'):
            cfg = yaml.safe_load(open(os.path.join(rospkg.RosPack().get_path('damn_rviz'), 'rviz', name)))
            panels = [p for p in cfg['Panels'] if p['Class'] == 'damn_rviz/VotesPanel']
            self.assertEqual(len(panels), 1, name)
            self.assertEqual(panels[0]['Space'], 'turn', name)

    def test_rviz_configs_use_existing_displays(self):
        classes = set()
        for p in ('/usr/share/rviz/plugin_description.xml',
                  os.path.join(rospkg.RosPack().get_path('damn_rviz'), 'plugin_description.xml')):
            import xml.etree.ElementTree as ET
            classes |= {c.get('name') for c in ET.parse(p).getroot().iter('class')}
        configs = glob.glob(os.path.join(rospkg.RosPack().get_path('damn_rviz'), 'rviz', '*.rviz'))
        self.assertGreaterEqual(len(configs), 2)
        for c in configs:
            cfg = yaml.safe_load(open(c))
            displays = cfg['Visualization Manager']['Displays']
            self.assertTrue(any(d['Class'] == 'damn_rviz/VoteHistogram' for d in displays), c)
            for d in displays:
                self.assertIn(d['Class'], classes, c)
            # rviz's own panels are built in (not in its plugin_description.xml)
            builtin = {'rviz/Displays', 'rviz/Help', 'rviz/Selection', 'rviz/Time', 'rviz/Tool Properties', 'rviz/Views'}
            for panel in cfg.get('Panels', []):
                self.assertIn(panel['Class'], classes | builtin, c)
            # every top-level launch file with an rviz config shares its name
            name = os.path.splitext(os.path.basename(c))[0]
            self.assertTrue(os.path.exists(os.path.join(self.launch, name + '.launch')), c)


if __name__ == '__main__':
    rostest.rosrun('damn_rviz', 'test_launch_files', TestLaunchFiles)
