#!/usr/bin/env python3
"""Each behavior's CPU in the running demo, from its own diagnostics: vote compute time
x vote rate (+ cloud processing x cloud rate for obstacle avoidance), as a % of one core.

  bench/behavior_cpu.py [seconds]   (with the demo running)
"""
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray


def main():
    rospy.init_node('behavior_cpu', anonymous=True)
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
    samples = {}

    def on_diag(arr):
        for st in arr.status:
            if ': behavior ' not in st.name:
                continue
            kv = {v.key: v.value for v in st.values}
            try:
                rate = float(kv.get('vote rate (Hz)', 0))
                vote_ms = float(kv.get('vote compute mean (us)', 0)) / 1000.0
                cloud_ms = float(kv.get('cloud processing mean (ms)', 0))
            except ValueError:
                continue
            samples.setdefault(st.name.split(': behavior ')[1], []).append((rate, vote_ms, cloud_ms))

    rospy.Subscriber('/diagnostics', DiagnosticArray, on_diag)
    end = time.time() + seconds
    while time.time() < end and not rospy.is_shutdown():
        time.sleep(0.2)
    print('| behavior | vote rate (Hz) | vote compute (ms) | cloud processing (ms, 10 Hz) | CPU (% of a core, sim time) |')
    print('|---|---|---|---|---|')
    for name, rows in sorted(samples.items()):
        rows = rows[1:] or rows  # the first window includes start-up
        rate = sum(r[0] for r in rows) / len(rows)
        vote = sum(r[1] for r in rows) / len(rows)
        cloud = sum(r[2] for r in rows) / len(rows)
        cpu = (rate * vote + 10.0 * cloud) / 10.0  # ms per s / 10 = percent
        print('| %s | %.1f | %.3f | %s | %.2f |' % (name, rate, vote, '%.2f' % cloud if cloud else '-', cpu))


if __name__ == '__main__':
    main()
