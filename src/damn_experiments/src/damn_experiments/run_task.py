"""The task a Dask worker runs for one run (runs.make_run): in a folder of its own, with its own
roscore port, ROS_HOME and log folder, run_scenario in its own process group under a
wall-clock limit. Returns what the submitting machine writes (no shared files): the result,
the launch output and the files of the run's outputs."""
import ctypes
import os
import random
import shutil
import signal
import socket
import subprocess
import tempfile
import threading
import time

import yaml

from damn_experiments import portable

LOG_LIMIT = 1 << 20  # bytes of launch output sent back (the end of it)
_PR_SET_PDEATHSIG = 1
_running = {}  # run id -> its run_scenario process, in this worker process
_lock = threading.Lock()


def stop(ids):
    """Ctrl-C to the runs of ids going on in this worker process (the submitting side calls it on
    every worker with Client.run when it is interrupted: a running task cannot be cancelled).
    Returns how many it stopped."""
    with _lock:
        procs = [_running[i] for i in ids if i in _running]
    for p in procs:
        try:
            os.killpg(p.pid, signal.SIGINT)
        except ProcessLookupError:
            pass
    return len(procs)


def ephemeral_ports(path='/proc/sys/net/ipv4/ip_local_port_range'):
    """(low, high) of the ports the kernel hands out for bind(0); None if it does not say."""
    try:
        with open(path) as f:
            low, high = (int(x) for x in f.read().split()[:2])
        return low, high
    except (OSError, ValueError):
        return None


def free_port(rng=random.SystemRandom()):
    """A free port for a run's roscore, below the kernel's ephemeral range where it has one.
    A port from bind(0) is free only until the kernel gives it to another socket: a node of a
    run beside it (every node's XML-RPC server binds port 0), whose server then answered this
    run's roslaunch as its master ('method "hasParam" is not supported': the run left no
    result, one in 144 of a claims batch). Below the range no such bind takes it."""
    ephemeral = ephemeral_ports()
    if ephemeral and ephemeral[0] > 2048:
        for _ in range(100):
            port = rng.randrange(1024, ephemeral[0])
            with socket.socket() as s:
                try:
                    s.bind(('127.0.0.1', port))
                except OSError:
                    continue
                return port
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def _die_with_parent():
    """In the child: SIGINT when the worker thread that started it dies (a worker killed or
    shut down mid-run), so that roslaunch ends the run's nodes instead of leaving them behind."""
    try:
        ctypes.CDLL('libc.so.6', use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGINT)
    except OSError:
        pass


def _stop(proc, grace=20.0):
    """Ctrl-C to the run's whole process group (roslaunch shuts its nodes down), then kill."""
    for sig, wait in ((signal.SIGINT, grace), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(wait)
            return
        except subprocess.TimeoutExpired:
            pass


def wall_limit(run):
    return 60 + 3 * run['timeout'] / max(run['real_time_factor'], 1.0)


def _read(path, limit=None):
    try:
        with open(path, 'rb') as f:
            if limit is not None and os.path.getsize(path) > limit:
                f.seek(-limit, os.SEEK_END)
            return f.read()
    except OSError:
        return None


def execute(run):
    """Runs one run here. Returns {'result': the result dict or None, 'log': launch output
    (text), 'ros_logs': the nodes' logs (.tar.gz bytes) when there is no result, 'outputs':
    {arg: bytes or None}, 'exit_code': int or 'wall-clock limit', 'host', 'worker' (its Dask
    address), 'wall_s'}."""
    folder = tempfile.mkdtemp(prefix='damn_run_%s_' % run['id'])
    try:
        return _execute(run, folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _execute(run, folder):
    launch = portable.materialize(run['launch'], os.path.join(folder, 'launch'))
    world = portable.materialize(run['world_ref'], os.path.join(folder, 'world'))
    result = os.path.join(folder, 'result.yaml')
    args = ['world:=' + world, 'result:=' + result, 'timeout:=%g' % run['timeout'],
            'real_time_factor:=%g' % run['real_time_factor']]
    if run['seed'] is not None:
        args.append('seed:=%d' % run['seed'])
    for i, (name, value) in enumerate(run['args']):
        if isinstance(value, dict):
            value = portable.materialize(value, os.path.join(folder, 'arg%d' % i))
        args.append('%s:=%s' % (name, value))
    outputs = {arg: os.path.join(folder, 'out', fname) for arg, fname in run['outputs'].items()}
    os.makedirs(os.path.join(folder, 'out'))
    args += ['%s:=%s' % (arg, p) for arg, p in outputs.items()]
    port = free_port()
    # Every node of the run on the loopback interface: a worker's host name need not resolve.
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_IP='127.0.0.1',
               ROS_HOME=os.path.join(folder, 'ros_home'), ROS_LOG_DIR=os.path.join(folder, 'ros_home', 'log'))
    env.pop('ROS_HOSTNAME', None)
    cmd = ['rosrun', 'damn_experiments', 'run_scenario', '-p', str(port), launch] + args
    log = os.path.join(folder, 'log.txt')
    limit = wall_limit(run)
    start = time.time()
    with open(log, 'w') as f:
        f.write('$ %s\n' % ' '.join(cmd))
        f.flush()
        proc = subprocess.Popen(cmd, env=env, cwd=folder, stdout=f, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True, preexec_fn=_die_with_parent)
        with _lock:
            _running[run['id']] = proc
        try:
            code = proc.wait(limit)
        except subprocess.TimeoutExpired:
            code = 'wall-clock limit'
        finally:
            if proc.poll() is None:
                _stop(proc)
            with _lock:
                _running.pop(run['id'], None)
        if code == 'wall-clock limit':
            f.write('\nrun_task: stopped after the wall-clock limit of %.0f s\n' % limit)
    row = None
    text = _read(result)
    if text:
        row = yaml.safe_load(text) or None
    return {'result': row, 'log': (_read(log, LOG_LIMIT) or b'').decode('utf-8', 'replace'),
            'ros_logs': None if row else _archive(env['ROS_LOG_DIR'], os.path.join(folder, 'ros_logs')),
            'outputs': {arg: _read(p) for arg, p in outputs.items()}, 'exit_code': code,
            'host': socket.gethostname(), 'worker': _worker_address(), 'wall_s': round(time.time() - start, 1)}


def _archive(folder, base):
    """The nodes' log files of a failed run (output="log" nodes write only there), a .tar.gz's bytes."""
    if not os.path.isdir(folder):
        return None
    return _read(shutil.make_archive(base, 'gztar', folder))


def _worker_address():
    """The Dask worker this runs on (None outside one)."""
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return None
