"""Where the data shipped with the package lives: the card sets, the patches, the examples.

In an installed wheel they are package data under ``arrow_analog/data/``
(the build copies the repository's top-level ``cards/``, ``patches/`` and
``examples/`` there); in a source checkout (an editable install) they are
those top-level folders themselves.  Both are found through
:mod:`importlib.resources`, so nothing depends on the working folder.

>>> (data_path("cards") / "cg29.yaml").is_file()
True
>>> data_path("patches", "arrow").is_dir()
True
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
from importlib import resources
from pathlib import Path

#: the folders of data the package carries
FOLDERS = ("cards", "patches", "examples")


def data_root() -> Path:
    """The folder holding ``cards/``, ``patches/`` and ``examples/``."""
    package = Path(str(resources.files("arrow_analog")))
    shipped = package / "data"
    if (shipped / "cards").is_dir():
        return shipped
    return package.parent            # a source checkout: the repository's top level


def shipped(name: str) -> Path | None:
    """A shipped example or patch named without its folder: ``oscillator``, ``arrow_rudder_doublet``, ``arrow``.

    So that ``arrow-analog run oscillator`` works from any folder.  None if
    there is no such example or patch.

    >>> shipped("arrow").name, shipped("oscillator").name, shipped("no such thing")
    ('arrow', 'oscillator.yaml', None)
    """
    name = str(name)
    if not name or any(c in name for c in "/\\") or name.startswith("."):
        return None
    stem = name[:-5] if name.endswith(".yaml") else name
    for p in (data_path("examples", f"{stem}.yaml"), data_path("patches", stem)):
        if p.exists():
            return p
    return None


def data_path(*parts: str) -> Path:
    """A path inside the shipped data, e.g. ``data_path("patches", "arrow")``."""
    if not parts or parts[0] not in FOLDERS:
        raise ValueError(f"shipped data lives in {', '.join(FOLDERS)}, not {parts[:1]}")
    return data_root().joinpath(*parts)


def cache_root() -> Path:
    """Where compiled work is kept between runs (generated kernels, settled patch structures):
    $ARROW_ANALOG_CACHE, else $XDG_CACHE_HOME/arrow_analog, else ~/.cache/arrow_analog."""
    env = os.environ.get("ARROW_ANALOG_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "arrow_analog"


def kept(folder: str, key: str):
    """What :func:`keep` kept in the cache's ``folder`` under ``key`` (JSON data), or None: nothing there, a
    file that cannot be read or parsed, or another key's."""
    try:
        entry = json.loads((cache_root() / folder / f"{key[:40]}.json").read_text(encoding="utf-8"))
        return entry["value"] if isinstance(entry, dict) and entry.get("key") == key else None
    except (OSError, ValueError, KeyError):
        return None


@functools.lru_cache(maxsize=None)
def code_digest(files: tuple, *also: str) -> bytes:
    """A SHA-256 of the source ``files`` (paths) and the strings ``also`` (versions): what a result kept in
    the cache depends on besides its own inputs, so that changed code never reads an old one.  Read once
    a process for each set of files.

    >>> code_digest((__file__,), "1.0") == code_digest((__file__,), "1.0") != code_digest((__file__,), "1.1")
    True
    """
    h = hashlib.sha256()
    for f in files:
        h.update(Path(f).read_bytes())
    for text in also:
        h.update(text.encode())
    return h.digest()


#: the most entries :func:`keep` leaves in one of the cache's folders; past it, the older half goes
KEEP_MOST = 1000


def keep(folder: str, key: str, value) -> None:
    """Keep ``value`` (JSON data) in the cache's ``folder`` under ``key`` (a hex digest), written whole or not at
    all.  A cache that cannot be written (read-only, full) is passed over: what it would have saved is done again.
    A folder that grows past :data:`KEEP_MOST` entries loses the older half (by when they were written)."""
    text = json.dumps({"key": key, "value": value})
    where = cache_root() / folder
    try:
        write_whole(where / f"{key[:40]}.json", lambda tmp: tmp.write_text(text, encoding="utf-8"))
        entries = list(where.glob("*.json"))
        if len(entries) > KEEP_MOST:
            for old in sorted(entries, key=lambda f: f.stat().st_mtime_ns)[:len(entries) // 2]:
                old.unlink(missing_ok=True)
    except OSError:
        pass


__all__ = ["FOLDERS", "cache_root", "code_digest", "keep", "kept", "data_root", "data_path", "shipped", "write_whole"]


def write_whole(path, write, make_folder: bool = True) -> Path:
    """Write a file whole or not at all: ``write(tmp)`` fills a temporary file beside ``path``
    (``.NAME.part``), which is renamed over ``path`` only when it is complete, so that an interrupted
    write leaves no half-written file.  ``make_folder``: make the folder it goes in if need be."""
    path = Path(path)
    if make_folder:
        path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.part")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path
