"""Runs a roslaunch file on a private master (a free port), so that benchmark runs never share a master, with
a wall-clock limit after which the launch gets SIGINT (its recorders close their bags) and then SIGKILL."""
import os
import signal
import subprocess
import time

from tb3_fsr.private_master import free_port, master_env


def run_launch(launch_file, args, log_path, timeout, stop_after=None):
    """roslaunch launch_file args... with output in log_path. Returns (wall seconds, timed_out). stop_after
    (wall s): end the launch then with SIGINT, as a user would (not a timeout)."""
    port = free_port()
    env = master_env(port)
    command = ["roslaunch", "-p", str(port), launch_file] + list(args)
    started = time.monotonic()
    limit = stop_after if stop_after is not None else timeout
    with open(log_path, "w") as log:
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        try:
            process.wait(timeout=limit)
            return time.monotonic() - started, False
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
            return time.monotonic() - started, stop_after is None
