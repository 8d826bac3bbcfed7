"""Ctrl-C and SIGTERM during a run (issue 9): one line "interrupted", exit 130 / 143, no
traceback, no results folder, no partial folder, no JIT files left, no interpreted fallback.

Real ``python -m symmoor`` processes (the only way to deliver a signal to the command), kept
to three short runs.
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _start(tmp_path, *args):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "symmoor", "run", "--model", "sls",
                             "--out", "res", *args], cwd=tmp_path, env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)


def _wait_for(proc, text, timeout=300.0):
    """Read stderr until a line contains ``text``; returns the lines read."""
    lines, t0 = [], time.monotonic()
    while time.monotonic() - t0 < timeout:
        line = proc.stderr.readline()
        if not line:
            break
        lines.append(line)
        if text in line:
            return lines
    proc.kill()
    raise AssertionError(f"never saw {text!r}: {''.join(lines)}")


def _finish(proc, lines):
    out, err = proc.communicate(timeout=120)
    return proc.returncode, "".join(lines) + err


def _clean(tmp_path):
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == [], left          # no results folder, no .res.partial-*, no jit_tmp*.c


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_during_integration(tmp_path, sig, code):
    proc = _start(tmp_path, "--duration", "300", "--no-jit")
    lines = _wait_for(proc, "t =")               # integration under way
    os.killpg(proc.pid, sig)                     # as the terminal / a job scheduler does
    rc, err = _finish(proc, lines)
    assert rc == code, err
    assert err.strip().splitlines()[-1].startswith("symmoor: interrupted"), err
    assert "Traceback" not in err and "IDAS failed" not in err, err
    _clean(tmp_path)


def test_ctrl_c_during_jit_compile_does_not_fall_back(tmp_path):
    proc = _start(tmp_path, "--duration", "20", "--jit")
    lines = _wait_for(proc, "run(s) of")         # model built; the first run compiles it
    time.sleep(1.0)
    os.killpg(proc.pid, signal.SIGINT)
    rc, err = _finish(proc, lines)
    assert rc == 130, err
    assert "interpreted" not in err and "Traceback" not in err, err
    assert err.strip().splitlines()[-1].startswith("symmoor: interrupted"), err
    _clean(tmp_path)


def test_ctrl_c_in_the_worker_pool(tmp_path):
    """Ctrl-C while forked workers integrate: the parent stops the pool and says so once."""
    proc = _start(tmp_path, "--duration", "200", "--no-jit", "--seed", "1-3", "--workers", "2")
    lines = _wait_for(proc, "seed 2: t =")       # seed 1 ran in the parent; seed 2 is in a worker
    os.killpg(proc.pid, signal.SIGINT)
    rc, err = _finish(proc, lines)
    assert rc == 130, err
    assert err.strip().splitlines()[-1].startswith("symmoor: interrupted"), err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    _clean(tmp_path)


@pytest.mark.parametrize("error", [SystemError("<function DM.__array__ at 0x7f> returned a result "
                                               "with an exception set"),
                                   RuntimeError("Error in Function::call for 'F' [IdasInterface]")])
def test_a_signal_surfacing_as_another_error_is_an_interrupt(tmp_path, monkeypatch, capsys, error):
    """SIGTERM whose Interrupted is raised inside a C extension's call reaches the command as that
    call's error (seen once in CI: SystemError from casadi's DM.__array__): the signal decides,
    exit 143 and one "interrupted" line, not "internal error" with exit 1."""
    import symmoor.cli as cli
    from symmoor import interrupts

    def run_hit_by_sigterm(args):
        interrupts._PENDING.append(int(signal.SIGTERM))      # what the handler records
        (tmp_path / "res").mkdir()                           # a folder the run had started
        raise error

    monkeypatch.setattr(cli, "_run", run_hit_by_sigterm)
    try:
        rc = cli.main(["run", "--out", str(tmp_path / "res")])
    finally:
        interrupts._PENDING.clear()
    err = capsys.readouterr().err
    assert rc == 143, err
    assert err.strip().splitlines()[-1].startswith("symmoor: interrupted (SIGTERM)"), err
    assert "internal error" not in err
    assert not (tmp_path / "res").exists()
