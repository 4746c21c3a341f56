"""A run's id (damn_experiments.runs) and the files that travel with it to a worker
(damn_experiments.portable): the id follows the content of the files a run names, its args,
seed, timeout and real-time factor, never the files' paths; a file outside the ROS packages
goes as its bytes (a world with its heightfield image), one inside as its package path."""
import os
import shutil
import tempfile
import unittest

import rospkg

from damn_experiments import portable, runs

SCENARIO = os.path.join(rospkg.RosPack().get_path('damn_bringup'), 'launch', 'scenario.launch')
WORLDS = os.path.join(rospkg.RosPack().get_path('damn_sim'), 'worlds')


class TestRuns(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='damn_runs_test_')

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as f:
            f.write(text)
        return path

    def run_of(self, world, args=(), seed=None, timeout=60.0, rtf=4.0):
        return runs.make_run(SCENARIO, world, args, seed, timeout, rtf, out=self.dir)

    def test_the_id_follows_content_not_paths(self):
        a = self.write('a/w.yaml', 'name: w\nsize: [10, 10]\n')
        b = self.write('b/w.yaml', 'name: w\nsize: [10, 10]\n')
        c = self.write('c/w.yaml', 'name: w\nsize: [12, 10]\n')
        self.assertEqual(self.run_of(a)['id'], self.run_of(b)['id'])
        self.assertNotEqual(self.run_of(a)['id'], self.run_of(c)['id'])
        for other in (self.run_of(a, ['mode:=priority']), self.run_of(a, seed=3), self.run_of(a, timeout=90.0),
                      self.run_of(a, rtf=0.0)):
            self.assertNotEqual(self.run_of(a)['id'], other['id'])
        # a config given as an arg counts by its content too
        k1 = self.write('k1/config.yaml', 'x: 1\n')
        k2 = self.write('k2/config.yaml', 'x: 1\n')
        k3 = self.write('k3/config.yaml', 'x: 2\n')
        ids = [self.run_of(a, ['behaviors_config:=' + k])['id'] for k in (k1, k2, k3)]
        self.assertEqual(ids[0], ids[1])
        self.assertNotEqual(ids[0], ids[2])

    def test_file_names_carry_the_world_and_the_id(self):
        r = self.run_of(self.write('w.yaml', 'name: w\n'), seed=2)
        self.assertEqual(os.path.basename(runs.result_path(r)), 'result_w_seed2_%s.yaml' % r['id'])
        self.assertEqual(os.path.basename(runs.log_path(r)), 'log_w_seed2_%s.txt' % r['id'])

    def test_a_package_file_goes_by_its_package_path(self):
        ref = portable.ref(os.path.join(WORLDS, 'slalom.yaml'))
        self.assertEqual((ref['package'], ref['path']), ('damn_sim', os.path.join('worlds', 'slalom.yaml')))
        self.assertNotIn('data', ref)
        self.assertEqual(portable.materialize(ref, self.dir), os.path.join(WORLDS, 'slalom.yaml'))

    def test_another_file_goes_with_its_heightfield_image(self):
        self.write('src/hills.yaml', 'name: hills\nterrain: {type: heightfield, image: img/h.png}\n')
        self.write('src/img/h.png', 'not really a png')
        ref = portable.ref(os.path.join(self.dir, 'src', 'hills.yaml'))
        self.assertNotIn('package', ref)
        path = portable.materialize(ref, os.path.join(self.dir, 'worker'))
        self.assertEqual(path, os.path.join(self.dir, 'worker', 'hills.yaml'))
        with open(os.path.join(self.dir, 'worker', 'img', 'h.png')) as f:
            self.assertEqual(f.read(), 'not really a png')


class TestFreePort(unittest.TestCase):
    """run_task.free_port: a run's roscore port, out of the kernel's bind(0) range."""

    def test_below_the_ephemeral_range_and_free(self):
        import socket
        from damn_experiments import run_task
        ephemeral = run_task.ephemeral_ports()
        self.assertIsNotNone(ephemeral)  # Linux says where bind(0) ports come from
        for _ in range(20):
            port = run_task.free_port()
            self.assertGreaterEqual(port, 1024)
            self.assertLess(port, ephemeral[0])
            with socket.socket() as s:
                s.bind(('127.0.0.1', port))  # and it is free

    def test_without_the_range_it_falls_back_to_the_kernels_choice(self):
        from damn_experiments import run_task
        self.assertIsNone(run_task.ephemeral_ports('/nonexistent/ip_local_port_range'))
        self.assertGreater(run_task.free_port(), 0)



if __name__ == '__main__':
    unittest.main()
