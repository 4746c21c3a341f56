"""Test fixture: real rviz under Xvfb (LIBGL_ALWAYS_SOFTWARE=1) on a free display, its log,
and screenshots of the whole screen. Shared by test_rviz_screenshot.py and
test_votes_panel_rviz.py."""
import os
import subprocess
import time

import matplotlib
matplotlib.use('Agg')
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

import bag_fixture  # noqa: E402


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


def changed_fraction(a, b, region):
    """Fraction of the pixels of `region` (a (rows, cols) slice pair) that differ by > 0.1."""
    d = np.abs(a[region] - b[region]).max(axis=2)
    return float((d > 0.1).mean())


class RvizUnderXvfb:
    """Xvfb of width x height on a free display, then rviz -d config; logs in `tmp`."""

    def __init__(self, tmp, config, width, height):
        self.tmp, self.width, self.height = tmp, width, height
        self.procs = []
        self.display = free_display()
        self.env = dict(os.environ, DISPLAY=':%d' % self.display, LIBGL_ALWAYS_SOFTWARE='1')
        self.start(['Xvfb', ':%d' % self.display, '-screen', '0', '%dx%dx24' % (width, height), '-nolisten', 'tcp'],
                   'xvfb.log')
        wait_for(lambda: os.path.exists('/tmp/.X11-unix/X%d' % self.display), 10, 'Xvfb')
        self.rviz_log = os.path.join(tmp, 'rviz.log')
        self.rviz = self.start(['stdbuf', '-oL', '-eL', 'rviz', '-d', config], 'rviz.log')

    def start(self, cmd, log, env=None):
        p = subprocess.Popen(cmd, env=env or self.env, stdout=open(os.path.join(self.tmp, log), 'w'),
                             stderr=subprocess.STDOUT)
        self.procs.append(p)
        return p

    def stop(self):
        for p in reversed(self.procs):
            bag_fixture.stop(p, timeout=10)

    def log(self):
        with open(self.rviz_log) as f:
            return f.read()

    def screenshot(self, name):
        """RGB float array of the whole screen, also saved as tmp/name."""
        path = os.path.join(self.tmp, name)
        subprocess.run(['import', '-display', ':%d' % self.display, '-window', 'root', path], check=True, timeout=20)
        img = mpimg.imread(path)
        if img.ndim == 2:  # ImageMagick writes an all-grey screen as a greyscale PNG
            img = np.stack([img] * 3, axis=-1)
        img = img[:, :, :3]
        assert img.shape[:2] == (self.height, self.width), img.shape
        return img

    def settled_screenshot(self, name, region, timeout=30):
        """Screenshots until two in a row agree in `region` and it is not blank (rviz has drawn)."""
        prev = [self.screenshot(name)]

        def settled():
            cur = self.screenshot(name)
            same = changed_fraction(prev[0], cur, region) == 0.0 and cur[region].std() > 0.01
            prev[0] = cur
            return same
        wait_for(settled, timeout, 'rviz to draw %s' % name)
        return prev[0]
