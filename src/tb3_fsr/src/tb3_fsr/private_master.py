"""A ROS master of one's own: a free port and a rosmaster on it, so that tests and benchmarks never share a
master (nor the user's)."""
import contextlib
import os
import socket
import subprocess
import time


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def master_env(port):
    """os.environ with ROS_MASTER_URI on `port`."""
    return dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d/" % port)


@contextlib.contextmanager
def private_master(timeout=10.0):
    """Starts `rosmaster --core` on a free port, waits (up to `timeout` s) until it accepts connections and
    yields the environment that points at it; stops it on exit."""
    port = free_port()
    env = master_env(port)
    proc = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.1)
        yield env
    finally:
        proc.terminate()
        proc.wait(timeout=10)
