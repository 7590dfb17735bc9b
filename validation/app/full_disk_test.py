"""A full output disk during `gsph run` (simulated with a file-size limit, SIGXFSZ ignored so that
writes fail with EFBIG as on a full disk): exit code 2 with a message naming the file and the
cause, no temporary files left behind, and the archive written before the failure still readable.
Usage: full_disk_test.py GSPH CASE.json"""
import os
import resource
import signal
import subprocess
import sys
import tempfile
import unittest

GSPH, CASE = sys.argv[1], sys.argv[2]


def run_gsph(out, extra=(), limit_bytes=None):
    def limit_file_size():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return subprocess.run([GSPH, "run", CASE, "-o", out, "--quiet", *extra], capture_output=True,
                          text=True, preexec_fn=limit_file_size if limit_bytes else None,
                          timeout=300)


class FullDisk(unittest.TestCase):
    def test_clear_error_and_nothing_lost(self):
        with tempfile.TemporaryDirectory() as tmp:
            # run.h5 grows with the stats table: its size after the first frame and at the end
            # of the run bracket a limit that the first frames pass and a later frame hits.
            first = run_gsph(os.path.join(tmp, "first"), ["--set", "time.end_time_s=0.001"])
            full = run_gsph(os.path.join(tmp, "full"))
            self.assertEqual((first.returncode, full.returncode), (0, 0), first.stderr + full.stderr)
            size_first = os.path.getsize(os.path.join(tmp, "first", "run.h5"))
            size_full = os.path.getsize(os.path.join(tmp, "full", "run.h5"))
            self.assertLess(size_first, size_full)
            out = os.path.join(tmp, "run")
            run = run_gsph(out, limit_bytes=(size_first + size_full) // 2)
            self.assertEqual(run.returncode, 2, run.stderr)
            self.assertIn("disk full", run.stderr)
            self.assertIn(out, run.stderr)  # the message names the file
            leftovers = [os.path.join(d, f) for d, _, files in os.walk(out) for f in files
                         if ".tmp" in f]
            self.assertEqual(leftovers, [])
            self.assertTrue(os.path.exists(os.path.join(out, "run.h5")))
            info = subprocess.run([GSPH, "info", os.path.join(out, "run.h5")], capture_output=True,
                                  text=True, timeout=60)
            self.assertEqual(info.returncode, 0, info.stderr)
            self.assertIn("frames", info.stdout)
            self.assertIn("checkpoint", info.stdout)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
