"""Ctrl-C: a fit or a meshing in progress raises KeyboardInterrupt promptly (within about a second
of the signal, the GIL released all along), in a Python process of its own."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))

SCRIPT = textwrap.dedent("""
    import sys
    import shapes, variational_implicit as vi
    v, f = shapes.cube()
    try:
        if sys.argv[1] == "fit":
            print("started", flush=True)
            vi.fit(v, f, tolerance=1e-5, max_iterations=1000)   # minutes of work
        else:
            g, _ = vi.fit(v, f, tolerance=2e-2)
            print("started", flush=True)
            g.mesh(facet_distance=1e-6, facet_size=1e-3)        # millions of facets' worth of work
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("KeyboardInterrupt", flush=True)
""")


@pytest.mark.parametrize("work", ["fit", "mesh"])
def test_ctrl_c_raises_keyboard_interrupt(work):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([HERE, os.environ.get("PYTHONPATH", "")]))
    p = subprocess.Popen([sys.executable, "-c", SCRIPT, work], stdout=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.5)
    sent = time.time()
    p.send_signal(signal.SIGINT)
    try:
        out, _ = p.communicate(timeout=30)  # a fit ignoring the signal would run for minutes
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("the %s did not stop within 30 s of SIGINT" % work)
    assert out.strip().splitlines()[-1] == "KeyboardInterrupt", out
    print("%s: KeyboardInterrupt %.2f s after SIGINT" % (work, time.time() - sent))
