#!/usr/bin/env python3
"""Supervision in closed loop (rostest node; supervision.test, supervision_planner.test,
supervision_field_of_regard.test): a scenario.launch driver whose parts run respawned (the
arbiters in one nodelet manager, the behaviors and planners in another). While the vehicle
cruises, each part of ~parts is killed in turn: a loader unloaded (rosnode kill, as `nodelet
unload` would), a manager or a node killed with SIGKILL (pid from the node's XML-RPC getPid),
as a crash would. What each kill must do depends on the part (`expect`):
- stop: a safety or required behavior, or the manager they run in: the vehicle is below
  0.1 m/s within `vote_timeout` + one cycle + braking (sim time), then drives on by itself;
  `delay_param` names a parameter (s) to add when the part is a safety behavior's input (the
  pan/tilt unit, without which the camera's clouds stop: obstacle avoidance's
  `max_input_age`);
- command: the command mux or the arbiters' manager: no command reaches the simulator, which
  brakes after its `command_timeout`; either the vehicle stops within that bound or the stack
  is back and commanding before it ran out;
- vote: a behavior that is neither safety nor required (a planner, a field-of-regard
  behavior): its last votes leave the arbitration (`active` false in `state`) within its
  arbiter's `vote_timeout` + one of its periods + one cycle, and it comes back active once
  respawned; the vehicle need not stop. With `gone: silent` (a field-of-regard behavior,
  whose ground votes stay on the arbiter's map until `max_vote_age`: places do not go stale
  with the voter), the arbiter's count of its accepted votes stops growing instead, and grows
  again once it is respawned;
- silent: a part that publishes `topic` (the field-of-regard arbiter's state, the pan/tilt
  unit's joint states): the topic falls silent, then flows again once the part is respawned.
Every kind: no collision ever, and at the end the goal. ~table: a YAML file for the rows (time
to stop, distance after the kill, time to resume; scripts/kill_respawn_table prints them)."""
import math
import os
import signal
import threading
import unittest
import xmlrpc.client

import rospy
import rostest
import rostopic
import yaml
from damn_msgs.msg import Command
from damn_sim.msg import Collision
from nav_msgs.msg import Odometry

STOPPED = 0.1   # m/s
CRUISING = 2.0  # m/s: a kill happens at speed
RESUMED = 1.0   # m/s: driving on again
HELD_BRAKE = 0.3  # m/s: below this damn_sim's speed controller holds the brake (simulation.cpp)
# s of sim time on top of each bound: one physics step, one command in flight and the
# simulator's lockstep (max_command_lag) letting the kill's own wall-clock latency through.
SLACK = 0.3
# s of sim time without a message on a `silent` part's topic that counts as silent
SILENCE = 0.5

# supervision.test's parts: config/demo.yaml's driver
DEFAULT_PARTS = [
    {'part': 'obstacle_avoidance loader (unload)', 'node': '/obstacle_avoidance', 'kill': 'unload', 'expect': 'stop'},
    {'part': 'goal_seeking loader (unload)', 'node': '/goal_seeking', 'kill': 'unload', 'expect': 'stop'},
    {'part': 'behaviors manager (SIGKILL)', 'node': '/damn_behaviors_manager', 'kill': 'sigkill', 'expect': 'stop'},
    {'part': 'command_mux loader (unload)', 'node': '/command_mux', 'kill': 'unload', 'expect': 'command'},
    {'part': 'arbiters manager (SIGKILL)', 'node': '/damn_manager', 'kill': 'sigkill', 'expect': 'command'},
]


def param(name, default):
    return float(rospy.get_param(name, default))


class SupervisionTest(unittest.TestCase):
    def setUp(self):
        self.cv = threading.Condition()
        self.odom = []  # (t, x, y, v)
        self.collisions = []
        self.commands = []  # sim t of each damn/command received
        self.messages = {}  # topic: sim t of each message received
        self.active = {}  # (state topic, behavior): [(sim t, active)]
        self.accepted = {}  # (state topic, behavior): [sim t of each state whose accepted count grew]
        self.count = {}  # (state topic, behavior): the last accepted count seen
        self.parts = rospy.get_param('~parts', DEFAULT_PARTS)
        for p in self.parts:
            self.assertIn(p.get('expect'), ('stop', 'command', 'vote', 'silent'), 'bad part %s' % p)
            self.assertIn(p.get('kill'), ('unload', 'sigkill'), 'bad part %s' % p)
        rospy.Subscriber('odom', Odometry, self.on_odom, queue_size=50)
        rospy.Subscriber('damn/command', Command, self.on_command, queue_size=50)
        rospy.Subscriber('damn_sim/collision', Collision, self.on_collision, queue_size=10)
        for topic in sorted({p['topic'] for p in self.parts if p['expect'] == 'silent'}):
            self.messages[topic] = []
        self.states = {p['state'] for p in self.parts if p['expect'] == 'vote'}
        # One subscription per topic, of its own type (rospy gives every subscriber of a topic
        # the first one's class: an AnyMsg one would hide the state's fields).
        for topic in sorted(set(self.messages) | self.states):
            cls, _, _ = rostopic.get_topic_class(rospy.resolve_name(topic), blocking=True)
            rospy.Subscriber(topic, cls, self.on_message, callback_args=topic, queue_size=50)
        world = rospy.get_param('~world')
        with open(world) as f:
            self.goal = yaml.safe_load(f)['goal']

    def on_odom(self, msg):
        p = msg.pose.pose.position
        with self.cv:
            self.odom.append((msg.header.stamp.to_sec(), p.x, p.y, msg.twist.twist.linear.x))
            self.cv.notify_all()

    def on_command(self, msg):
        with self.cv:
            self.commands.append(rospy.get_time())

    def on_message(self, msg, topic):
        with self.cv:
            if topic in self.messages:
                self.messages[topic].append(rospy.get_time())
            if topic not in self.states:
                return
            t = msg.header.stamp.to_sec()
            for b in msg.behaviors:
                key = (topic, b.name)
                self.active.setdefault(key, []).append((t, b.active))
                if b.accepted != self.count.get(key, b.accepted) and b.accepted > 0:  # (a respawned arbiter counts anew)
                    self.accepted.setdefault(key, []).append(t)
                self.count[key] = b.accepted

    def command_gap(self, t0):
        """(start, end): sim times of the longest the vehicle went without a command since t0."""
        ts = [t for t in self.commands if t < t0][-1:] + [t for t in self.commands if t >= t0] + [self.odom[-1][0]]
        return max(zip(ts, ts[1:]), key=lambda g: g[1] - g[0]) if len(ts) > 1 else (float('-inf'), self.now())

    def speed_at(self, t):
        """m/s, the odometry's speed at sim time t (the first sample at or after it)."""
        return next((v for s, _, _, v in self.odom if s >= t), self.speed())

    def on_collision(self, msg):
        with self.cv:
            self.collisions.append(msg.object)
            self.cv.notify_all()

    def wait_for(self, condition, wall_timeout, what):
        """Blocks until condition() (under the lock, on each odom) or fails after wall_timeout."""
        with self.cv:
            ok = self.cv.wait_for(lambda: rospy.is_shutdown() or self.collisions or condition(), wall_timeout)
            self.assertFalse(self.collisions, 'collision with %s while waiting for: %s' % (self.collisions, what))
            last = self.odom[-1] if self.odom else None
        self.assertTrue(ok, '%s: not within %.0f s of wall time (last odom t, x, y, v: %s)' % (what, wall_timeout, last))

    def speed(self):
        return self.odom[-1][3] if self.odom else 0.0

    def now(self):
        return self.odom[-1][0] if self.odom else 0.0

    def distance_since(self, t0):
        pts = [(x, y) for t, x, y, _ in self.odom if t >= t0]
        return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))

    def seen(self, p, active, since):
        """The state times after `since` at which `vote` part p's behavior was (not) active."""
        return [t for t, a in self.active.get((p['state'], p['behavior']), []) if a == active and t > since]

    def silence_after(self, times, t0, silence=SILENCE):
        """(the last of `times` before a gap of `silence` after t0, the first time after that
        gap), either None while not seen."""
        ts = [t for t in times if t >= t0 - silence] + [self.now()]
        for a, b in zip(ts, ts[1:]):
            if b - a >= silence:
                after = [t for t in times if t > a]
                return a, (after[0] if after else None)
        return None, None

    def alive(self, p):
        """p is up and doing its job (so that a kill can be told from a part not yet started)."""
        now = self.now()
        if p['expect'] == 'vote':
            grew = self.accepted.get((p['state'], p['behavior']), [])
            return bool(self.seen(p, True, now - 1.0)) and bool(grew) and grew[-1] > now - 2.0
        if p['expect'] == 'silent':
            return bool(self.messages[p['topic']]) and self.messages[p['topic']][-1] > now - SILENCE / 2
        return True

    def node_api(self, node):
        code, msg, uri = rospy.get_master().lookupNode(node)
        self.assertEqual(code, 1, 'no node %s: %s' % (node, msg))
        return xmlrpc.client.ServerProxy(uri)

    def sigkill(self, node):
        code, msg, pid = self.node_api(node).getPid(rospy.get_name())
        self.assertEqual(code, 1, msg)
        os.kill(pid, signal.SIGKILL)

    def unload(self, node):
        # What `rosnode kill` does: the loader shuts down and its bond unloads the nodelet.
        code, msg, _ = self.node_api(node).shutdown(rospy.get_name(), 'test_supervision: unload')
        self.assertEqual(code, 1, msg)

    def test_each_part_killed_in_turn_stops_the_vehicle_and_it_drives_on(self):
        vote_timeout = param('speed_arbiter/vote_timeout', 1.0)
        cycle = 1.0 / param('speed_arbiter/rate', 10.0)
        command_timeout = param('damn_sim/vehicle/command_timeout', 0.5)  # damn_sim's default
        max_decel = param('damn_sim/vehicle/max_decel', 3.0)
        max_accel = param('damn_sim/vehicle/max_accel', 1.0)
        kp = param('damn_sim/vehicle/speed_kp', 2.0)
        cruise = param('goal_seeking/cruise_speed', 3.0)

        def braking(v):
            # damn_sim's PI speed controller towards 0: saturated at max_decel down to
            # max_decel / kp, then exponential at rate kp down to the held brake.
            knee = max_decel / kp
            return max(0.0, v - knee) / max_decel + math.log(max(min(v, knee), HELD_BRAKE) / HELD_BRAKE) / kp + 0.1
        rows = []
        for p in self.parts:
            name, expect = p['part'], p['expect']
            self.wait_for(lambda: self.speed() > CRUISING and self.alive(p), 120,
                          'cruising at > %.1f m/s, the %s up, before killing it' % (CRUISING, name))
            with self.cv:
                v0 = self.speed()
            (self.unload if p['kill'] == 'unload' else self.sigkill)(p['node'])
            with self.cv:
                t0 = self.now()  # sim time the kill returned
            row = {'part': name, 'expect': expect, 'speed_at_kill': round(v0, 2)}
            if expect in ('vote', 'silent'):
                row.update(self.part_gone_and_back(p, t0))
                rows.append(row)
                continue
            # What stops the vehicle: a behavior's votes go stale after vote_timeout and the next
            # cycle is invalid; without the arbiters or the mux no command reaches the simulator,
            # which brakes after its command_timeout (the mux's own state_timeout only matters
            # while the mux lives). Until the stop, the vehicle follows its last command.
            react = vote_timeout + cycle if expect == 'stop' else command_timeout
            if 'delay_param' in p:
                react += param(p['delay_param'], 1.0)
            bound = react + braking(min(cruise, v0 + max_accel * react)) + SLACK
            # The mux or the arbiters may be back (respawned) before the simulator's command
            # timeout ran out: then a live stack commands the vehicle again and it need not stop.
            # A behavior's death must stop it through the arbiters, whatever the respawn does.
            can_outrun = expect == 'command'
            self.wait_for(lambda: abs(self.speed()) < STOPPED or (can_outrun and self.now() > t0 + bound), 60,
                          'stopped after killing the %s' % name)
            with self.cv:
                stopped = abs(self.speed()) < STOPPED
                t_stop = self.now()
                dist = self.distance_since(t0)
                gap_start, gap_end = self.command_gap(t0)
                gap = gap_end - gap_start
            row.update({'bound': round(bound, 2), 'distance': round(dist, 2), 'stopped': stopped})
            if not stopped:
                # Commands back before damn_sim's command timeout ran out, or after it: then the
                # simulator must have been braking from the timeout until the commands came back.
                # (From its last command it may still accelerate for command_timeout at max_accel,
                # then it brakes at up to max_decel: after command_timeout + SLACK it is slower.)
                if gap > command_timeout + SLACK:
                    self.assertLess(self.speed_at(gap_end), self.speed_at(gap_start) - 0.1,
                                    'the %s: the vehicle neither stopped within %.2f s nor braked in a command gap '
                                    'of %.2f s (%.2f m/s at its start, %.2f m/s when commands came back)' % (
                                        name, bound, gap, self.speed_at(gap_start), self.speed_at(gap_end)))
                row.update({'time_to_stop': round(gap, 2), 'time_to_resume': round(gap, 2)})
                rospy.loginfo('supervision: %s (back before the command timeout: no stop needed)', row)
                rows.append(row)
                continue
            self.wait_for(lambda: self.speed() > RESUMED, 120, 'driving on after the %s was killed' % name)
            with self.cv:
                t_resume = self.now()
            row.update({'time_to_stop': round(t_stop - t0, 2), 'time_to_resume': round(t_resume - t0, 2)})
            rospy.loginfo('supervision: %s', row)
            rows.append(row)
        gx, gy, tol = self.goal['x'], self.goal['y'], self.goal.get('tolerance', 3.0)
        self.wait_for(lambda: math.hypot(self.odom[-1][1] - gx, self.odom[-1][2] - gy) < tol, 180,
                      'at the goal after every kill')
        with self.cv:
            t_goal = self.now()
        for r in rows:
            r['outcome'] = '%s in bound, back, goal at %.1f s' % ('stopped' if r['expect'] in ('stop', 'command') else 'gone',
                                                                  t_goal) \
                if r['time_to_stop'] <= r['bound'] else 'LATE (%.2f s > %.2f s), back, goal at %.1f s' % (
                    r['time_to_stop'], r['bound'], t_goal)
        table = rospy.get_param('~table', '')
        if table:
            with open(table, 'w') as f:
                yaml.safe_dump({'rows': rows, 'goal_time': round(t_goal, 1), 'collisions': len(self.collisions)}, f)
        for r in rows:
            self.assertLessEqual(r['time_to_stop'], r['bound'], 'the %s: gone %.2f s after the kill, bound %.2f s (%s)' % (
                r['part'], r['time_to_stop'], r['bound'], rows))
        self.assertEqual(self.collisions, [])

    def part_gone_and_back(self, p, t0):
        """For a `vote` or `silent` part killed at sim time t0: waits until it is gone and back;
        its row's time_to_stop (s from t0 until it is gone), bound, time_to_resume, distance
        after the kill until it was back, and whether the vehicle stopped meanwhile."""
        name = p['part']
        if p['expect'] == 'vote':
            # Its last votes count until they are vote_timeout old (stamped up to one of its own
            # periods before the kill); the first cycle after that leaves it out.
            arbiter = p.get('arbiter', 'turn_arbiter')
            own_period = 1.0 / float(rospy.get_param(p['node'] + '/rate', 10.0))
            cycle = 1.0 / param(arbiter + '/rate', 10.0)
            if p.get('gone', 'inactive') == 'inactive':
                bound = param(arbiter + '/vote_timeout', 1.0) + own_period + cycle + SLACK
                self.wait_for(lambda: self.seen(p, False, t0), 60, 'the %s out of %s after its kill' % (p['behavior'], p['state']))
                with self.cv:
                    gone = self.seen(p, False, t0)[0]
                self.wait_for(lambda: self.seen(p, True, gone), 120,
                              'the %s active again in %s (respawned)' % (p['behavior'], p['state']))
                with self.cv:
                    back = self.seen(p, True, gone)[0]
            else:
                # Its accepted count grows at its own rate: silent for two periods = gone.
                times, silence = self.accepted.setdefault((p['state'], p['behavior']), []), 2.0 * own_period + cycle
                what = "the %s's accepted votes in %s" % (p['behavior'], p['state'])
                bound = own_period + cycle + SLACK
        else:
            # A dead part publishes nothing more: at most what was in flight at the kill.
            times, silence, what = self.messages[p['topic']], SILENCE, p['topic']
            bound = SILENCE + SLACK
        if p['expect'] == 'silent' or p.get('gone') == 'silent':
            self.wait_for(lambda: self.silence_after(times, t0, silence)[1] is not None, 120,
                          '%s stopping after killing the %s, then coming again' % (what, name))
            with self.cv:
                last, back = self.silence_after(times, t0, silence)
            gone = max(last, t0)
        with self.cv:
            stopped = any(abs(v) < STOPPED for t, _, _, v in self.odom if t0 <= t <= back)
            dist = self.distance_since(t0) - self.distance_since(back)
        row = {'time_to_stop': round(gone - t0, 2), 'bound': round(bound, 2), 'time_to_resume': round(back - t0, 2),
               'distance': round(dist, 2), 'stopped': stopped}
        rospy.loginfo('supervision: %s %s', name, row)
        return row


if __name__ == '__main__':
    rospy.init_node('test_supervision')
    rostest.rosrun('damn_bringup', 'test_supervision', SupervisionTest)
