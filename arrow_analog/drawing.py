"""A run's pictures, drawn by a second process while the command writes the recording.

``arrow-analog run`` trims and flies in about 1.5 s, then writes the recording (CSV, 0.5 s),
draws the strip chart (0.5 s) and, for the default job, the instrument panel (0.4 s), and
matplotlib takes 0.4 s to import: on one core, while the machine's second core idles.  So a
command that will draw starts a :class:`Drawer` first of all, before numba is imported (a fork
is not safe once numba's threads exist).  What runs where:

=====================================  ===============================================
the command's process                  the drawing worker (forked at the start)
=====================================  ===============================================
imports, trim, flight, the printing;   imports matplotlib and draws a small figure, so
tells the worker what to prepare       that its fonts and PNG writer are loaded; builds
(:meth:`Drawer.prepare`)               the panel's faces and the strip chart's frame
sends the recording and the drawings   takes them
writes the recording (CSV or NPZ)      draws the strip chart, then the panel, each
                                       written whole (``resources.write_whole``)
prints each drawing's line in turn,    reports each drawing as it is done, and stops
as its report comes in                 at the first that fails
=====================================  ===============================================

The recording stays with the command's process because it is the one output that needs no
matplotlib: writing it there, and drawing in the worker, overlaps the two longest jobs.

A drawing that fails in the worker is raised in the command's process where it would have been
raised had it been drawn there: the same exception, the same message and exit status (the worker's
traceback, should one be printed, as its cause).  The worker prints nothing.

Ctrl-C (SIGINT to the process group, as a terminal sends it) is the command's to act on: the worker
ignores it, so that a flight cut short still has its chart drawn there.  Interrupted while it waits
for a drawing, the command stops the worker (:meth:`Drawer.close`): SIGTERM, which the worker turns
into an exception so that ``write_whole`` removes its partial file, and then waits for it to end.  If
the command goes away the worker reads the end of its pipe and ends too.

Where there is no fork (not Linux), where this process has imported numba or runs other threads, or
with ``ARROW_ANALOG_DRAW_HERE=1`` in the environment (for tests, and for a user who wants one
process), the drawings are made in this process instead, in the same order, when their results are
asked for: exactly as before there was a worker.
"""
from __future__ import annotations

import os
import pickle
import signal
import sys
import threading
import traceback

#: set (to anything but "" or "0") to draw in the command's own process
HERE = "ARROW_ANALOG_DRAW_HERE"
#: how long the worker is given to end once told to stop, s (then it is killed)
STOP_WAIT = 5.0


def strip_chart(rec, nets, path, title="", overloaded=()):
    """The strip chart of a run (:func:`arrow_analog.plots.strip_chart`); its path.  On the frame
    built while the run flew, if the worker was told to prepare one of as many strips."""
    from . import plots
    frame = _READY.pop("strip chart", None)
    if frame is not None and len(frame.strips) != len(nets):
        frame = None
    return plots.strip_chart(rec, nets, path, title=title, overloaded=overloaded, frame=frame)


def panel(rec, path, at, title=""):
    """The instrument panel at time ``at`` (:func:`arrow_analog.flight.panel.panel_at`), under the first
    name free when it is drawn (after the strip chart, as before); its path.  On the faces built
    while the run flew, if the worker was told to prepare them."""
    from .flight.panel import panel_at
    from .recording import free_name
    return panel_at(rec, free_name(path), at, title=title, figure=_READY.pop("panel", None))[0]


def _strip_chart_frame(strips):
    from .plots import strip_chart_frame
    return strip_chart_frame(strips)


def _panel_faces():
    from .plots import panel_figure
    return panel_figure({})


#: what a drawing may be: its name in :meth:`Drawer.draw` -> the function drawing it
DRAWINGS = {"strip chart": strip_chart, "panel": panel}
#: what of a drawing can be built before its recording exists (:meth:`Drawer.prepare`)
PREPARE = {"strip chart": _strip_chart_frame, "panel": _panel_faces}
#: in the worker, what was prepared, by drawing (each used once, by the next of its drawings)
_READY = {}


def can_fork() -> bool:
    """Whether a worker may be forked now: on Linux, numba not imported here, one thread, not refused."""
    return (sys.platform.startswith("linux") and hasattr(os, "fork") and "numba" not in sys.modules
            and threading.active_count() == 1 and os.environ.get(HERE, "") in ("", "0"))


class _Stopped(BaseException):
    """The worker was told to stop (SIGTERM)."""


class _RemoteTraceback(Exception):
    """The worker's traceback of a drawing that failed, as text (the cause of the error raised here)."""

    def __str__(self):
        return self.args[0]


class Drawer:
    """Draws a run's pictures: in a worker process forked now if :func:`can_fork`, else in this one.

    :meth:`prepare` has the worker build what it can of a drawing before the run; :meth:`draw`
    hands over the recording and the drawings, and the iterator it returns gives each drawing's
    result (a path) in order, raising a drawing's error where it comes.  :meth:`close` ends the
    worker, stopping a drawing under way; a ``with`` block closes it.
    """

    def __init__(self, worker: bool | None = None):
        """``worker``: True or False, or None for :func:`can_fork`."""
        self.pid = None
        if worker if worker is not None else can_fork():
            self._fork()

    # ------------------------------------------------------------------ this process
    def _fork(self):
        from_parent, to_worker = os.pipe()             # (read, write)
        from_worker, to_parent = os.pipe()
        pid = os.fork()
        if pid == 0:                                   # the worker: never returns
            code = 1
            try:
                os.close(to_worker)
                os.close(from_worker)
                code = _serve(os.fdopen(from_parent, "rb"), os.fdopen(to_parent, "wb"))
            finally:
                os._exit(code)                         # no atexit, no flush of what the command buffered
        os.close(from_parent)
        os.close(to_parent)
        self.pid = pid
        self._send = os.fdopen(to_worker, "wb")
        self._receive = os.fdopen(from_worker, "rb")

    def _tell(self, message) -> bool:
        """Send the worker a message; False if it is gone (then closed, and what follows is drawn here)."""
        try:
            pickle.dump(message, self._send, protocol=pickle.HIGHEST_PROTOCOL)
            self._send.flush()
        except BrokenPipeError:
            self.close()
            return False
        return True

    def prepare(self, name, **kw):
        """Have the worker build, while it waits, what the drawing ``name`` (of :data:`PREPARE`) needs
        before its recording: ``"strip chart"``, ``strips=N``; ``"panel"``.  Here: nothing."""
        if self.pid is not None:
            self._tell(("prepare", name, kw))

    def draw(self, rec, drawings):
        """Draw ``drawings``, ``[(name, keywords)]`` (names of :data:`DRAWINGS`), of the recording ``rec``;
        an iterator of their results, in order.  In the worker they are drawn now, while the caller goes
        on; here, each as its result is asked for."""
        drawings = [(name, dict(kw)) for name, kw in drawings]
        if self.pid is not None and drawings and self._tell(("draw", rec, drawings)):
            return self._reports(rec, drawings)
        return (DRAWINGS[name](rec, **kw) for name, kw in drawings)

    def _reports(self, rec, drawings):
        for i, (name, kw) in enumerate(drawings):
            try:
                report = pickle.load(self._receive)
            except (EOFError, OSError, pickle.UnpicklingError):   # the worker died: what is left, here
                self.close()
                for name, kw in drawings[i:]:
                    yield DRAWINGS[name](rec, **kw)
                return
            if report[0] == "failed":
                error, text = report[1], report[2]
                error.__cause__ = _RemoteTraceback(text)
                raise error
            yield report[1]

    def close(self):
        """End the worker: tell it there is no more to draw; if it is drawing, stop it (SIGTERM, then
        SIGKILL after :data:`STOP_WAIT` s); wait for it.  Idempotent."""
        if self.pid is None:
            return
        pid, self.pid = self.pid, None
        for f in (self._send, self._receive):
            try:
                f.close()
            except OSError:
                pass
        try:
            os.kill(pid, signal.SIGTERM)               # an idle worker ends at the end of its pipe anyway
        except ProcessLookupError:
            pass
        _reap(pid, STOP_WAIT)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _reap(pid, wait):
    import time
    end = time.monotonic() + wait
    while True:
        try:
            done, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            return
        if done:
            return
        if time.monotonic() > end:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return
        time.sleep(0.005)


# ---------------------------------------------------------------------- the worker
def _stop(signum, frame):
    signal.signal(signal.SIGTERM, signal.SIG_IGN)      # once: the unwinding is not itself cut short
    raise _Stopped()


def _serve(requests, reports) -> int:
    """The worker's life: warm up, then prepare what it is told to, and draw each request's drawings,
    reporting each; its exit status."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)       # Ctrl-C is the command's to act on
    signal.signal(signal.SIGTERM, _stop)
    devnull = os.open(os.devnull, os.O_RDWR)           # it reads and prints nothing (stderr stays, for warnings)
    os.dup2(devnull, 0)
    os.dup2(devnull, 1)
    try:
        _warm_up()
        while True:
            try:
                message = pickle.load(requests)
            except EOFError:                           # the command has nothing more, or went away
                return 0
            if message[0] == "prepare":
                _, name, kw = message
                try:
                    _READY[name] = PREPARE[name](**kw)
                except Exception:                      # only time lost: the drawing is built from the start
                    _READY.pop(name, None)
                continue
            _, rec, drawings = message
            for name, kw in drawings:
                try:
                    report = ("done", DRAWINGS[name](rec, **kw))
                except _Stopped:
                    raise
                except BaseException as e:             # sent back, raised there; never printed here
                    report = ("failed", *_portable(e))
                pickle.dump(report, reports, protocol=pickle.HIGHEST_PROTOCOL)
                reports.flush()
                if report[0] == "failed":
                    break
    except BaseException:                              # stopped, or the command went away: quietly
        return 1


def _portable(e):
    """(error, its traceback as text): the error itself if it crosses a pipe intact, else a stand-in
    with its message (an :class:`AnalogError` still one, so that the command prints it on one line)."""
    from .errors import AnalogError
    text = "".join(traceback.format_exception(type(e), e, e.__traceback__))
    try:
        copy = pickle.loads(pickle.dumps(e, protocol=pickle.HIGHEST_PROTOCOL))
        if type(copy) is type(e) and str(copy) == str(e):
            return e.with_traceback(None), text
    except Exception:
        pass
    stand_in = AnalogError(str(e)) if isinstance(e, AnalogError) else RuntimeError(f"{type(e).__name__}: {e}")
    return stand_in, text


def _warm_up():
    """Import matplotlib and draw a small figure with text, so that the fonts, the Agg renderer and
    the PNG writer are loaded before the recording comes."""
    import io

    from .plots import _figure
    fig = _figure((2.0, 1.5))
    ax = fig.add_subplot(1, 1, 1)
    ax.plot([0.0, 1.0], [0.0, 1.0])
    ax.set_ylabel("V", fontsize=9)
    ax.set_title("t", fontsize=10)
    fig.savefig(io.BytesIO(), format="png", dpi=30)
