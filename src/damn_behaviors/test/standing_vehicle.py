"""What the behavior rostests with a standing vehicle share: a vehicle at the odom origin
facing +x (tf odom -> base_link and odometry, map = odom), point clouds in base_link, waiting
for a condition, and an even-odd point-in-polygon test independent of the C++ one. Imported
by the test scripts beside it."""
import struct
import time

from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import PointCloud2, PointField


def inside(poly, x, y):
    """Even-odd point in polygon (points with .x, .y)."""
    c = False
    for i in range(len(poly)):
        a, b = poly[i], poly[i - 1]
        if (a.y > y) != (b.y > y) and x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x:
            c = not c
    return c


def cloud(rows, stamp, short=False, dense=False):
    """An organized xyz cloud in base_link (rows of (x, y, z)); short: data cut in half (malformed)."""
    msg = PointCloud2()
    msg.header.stamp = stamp
    msg.header.frame_id = 'base_link'
    msg.height = len(rows)
    msg.width = len(rows[0])
    msg.fields = [PointField('x', 0, PointField.FLOAT32, 1), PointField('y', 4, PointField.FLOAT32, 1),
                  PointField('z', 8, PointField.FLOAT32, 1)]
    msg.point_step = 12
    msg.row_step = 12 * msg.width
    msg.data = b''.join(struct.pack('<fff', *p) for row in rows for p in row)
    if short:
        msg.data = msg.data[:len(msg.data) // 2]
    msg.is_dense = dense
    return msg


def publish_standing(tf_broadcaster, odom_pub, stamp):
    """tf odom -> base_link and odometry of a vehicle at rest at the odom origin, facing +x."""
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = 'odom'
    t.child_frame_id = 'base_link'
    t.transform.rotation.w = 1.0
    tf_broadcaster.sendTransform(t)
    o = Odometry()
    o.header.stamp = stamp
    o.header.frame_id = 'odom'
    o.child_frame_id = 'base_link'
    o.pose.pose.orientation.w = 1.0
    odom_pub.publish(o)


def map_is_odom(static_broadcaster):
    """A static identity tf map -> odom."""
    t = TransformStamped()
    t.header.frame_id = 'map'
    t.child_frame_id = 'odom'
    t.transform.rotation.w = 1.0
    static_broadcaster.sendTransform(t)


def wait_for(lock, pred, timeout=15.0):
    """pred() (called with lock held) every 50 ms until it is truthy: its value, or None after timeout s."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        with lock:
            r = pred()
        if r:
            return r
        time.sleep(0.05)
    return None


def store_diagnostics(table, msg):
    """Each status of a DiagnosticArray into table: {status name: {key: value}}."""
    for s in msg.status:
        table[s.name] = {kv.key: kv.value for kv in s.values}
