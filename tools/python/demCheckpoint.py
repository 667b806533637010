#!/usr/bin/env python3
"""Read a dpmFoam DEM checkpoint (HDF5, see doc/fileFormats.md).

    from demCheckpoint import load
    c = load("checkpoints/demState_0.5.h5")   # dict of numpy arrays
    c["particles"]["x"], c["phases"]["name"], c["attrs"]["time"]

load() verifies every dataset's checksum (verify=False skips it: the
positional ones and the keyed ones of the row datasets, whatever the
number of processors that wrote the file) and
raises CheckpointError for a missing, truncated, incomplete or corrupt
file, with a one-line message naming the file and the object.

CLI:  demCheckpoint.py FILE [--no-verify]   prints a summary; on a bad file
      one line "demCheckpoint.py: ERROR: ..." and exit status 1
"""
import sys
import numpy as np
import h5py

_PHI = np.uint64(0x9E3779B97F4A7C15)


class CheckpointError(ValueError):
    """A checkpoint that cannot be read: missing, not HDF5, truncated,
    incomplete, corrupt or of another layout."""


def _mix(z):
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def checksum(raw, word_offset=0):
    """Positional checksum of bytes (see h5Io.H)."""
    b = bytes(raw)
    b += b"\0" * ((-len(b)) % 8)
    w = np.frombuffer(b, dtype="<u8")
    k = np.arange(1, len(w) + 1, dtype=np.uint64) + np.uint64(word_offset)
    with np.errstate(over="ignore"):
        return int(np.sum(_mix(w + _PHI * k), dtype=np.uint64))


def row_keys(cols):
    """Row keys folded from key columns (2-D uint64 arrays, one row per
    row): K = v0, then K = mix(K) ^ v for every further word."""
    key = None
    with np.errstate(over="ignore"):
        for c in cols:
            for j in range(c.shape[1]):
                v = c[:, j]
                key = v.copy() if key is None else (_mix(key) ^ v)
    return key


def keyed_checksum(a, keys):
    """Keyed checksum of the rows of a (see h5Io.H): order independent."""
    w = np.ascontiguousarray(a).view("<u8").reshape(len(keys), -1)
    c = np.uint64(w.shape[1])
    j = np.arange(1, w.shape[1] + 1, dtype=np.uint64)
    with np.errstate(over="ignore"):
        k = c * keys[:, None] + j[None, :]
        return int(np.sum(_mix(w + _PHI * k), dtype=np.uint64))


def _as_words(v):
    a = np.ascontiguousarray(v)
    return a.reshape(len(a), -1).view("<u8")


def _read(ds, verify):
    v = ds[()]
    if verify and "checksum" in ds.attrs:
        want = int(np.int64(ds.attrs["checksum"]).view(np.uint64))
        if "checksumKey" in ds.attrs:
            key = ds.attrs["checksumKey"]
            key = key.decode() if isinstance(key, bytes) else key
            got = 0
            if len(v):
                g = ds.parent
                keys = row_keys([_as_words(g[n][()]) for n in key.split()])
                got = keyed_checksum(v, keys)
        else:
            raw = v.rstrip(b"\0") if isinstance(v, bytes) \
                else np.ascontiguousarray(v).tobytes()
            got = checksum(raw)
        if got != want:
            raise CheckpointError("%s: checksum mismatch (corrupt)" % ds.name)
    if isinstance(v, bytes):
        return v.rstrip(b"\0").decode()
    if v.dtype.kind == "S":
        return [s.decode() for s in v]
    return v


def load(path, verify=True):
    """Return the checkpoint as nested dicts of numpy arrays/strings;
    CheckpointError if it cannot be read or (verify) does not verify."""
    try:
        return _load(path, verify)
    except CheckpointError as e:
        raise CheckpointError("%s: %s" % (path, e)) from None
    except (OSError, KeyError, ValueError, TypeError) as e:
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise CheckpointError("%s: cannot be read (%s): not a complete "
                              "dpmFoam checkpoint" % (path, msg)) from None


def _load(path, verify):
    out = {}
    with h5py.File(path, "r") as f:
        if f.attrs.get("complete", 0) != 1:
            raise CheckpointError("incomplete checkpoint")
        out["attrs"] = {k: (v.decode() if isinstance(v, bytes) else v)
                        for k, v in f.attrs.items()}

        def walk(g):
            d = {}
            for k, v in g.items():
                d[k] = walk(v) if isinstance(v, h5py.Group) else _read(v, verify)
            return d
        out.update(walk(f))
    return out


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0
    try:
        c = load(argv[0], verify="--no-verify" not in argv)
    except CheckpointError as e:
        print("demCheckpoint.py: ERROR: %s" % e, file=sys.stderr)
        return 1
    a = c["attrs"]
    p = c["particles"]
    print("%s: t = %g s, step %d, dt = %g s, %d particles"
          % (argv[0], a["time"], a["step"], a["deltaT"], len(p["id"])))
    names = c["phases"]["name"]
    for i, n in enumerate(names):
        sel = p["phase"] == i
        d = p["d"][sel]
        print("  phase %-10s rho %g: %d particles%s" % (
            n, c["phases"]["density"][i], sel.sum(),
            ", d %.4g..%.4g m" % (d.min(), d.max()) if len(d) else ""))
    print("  contacts: %d pair, %d wall histories"
          % (len(c["contacts"]["pair"]["xi"]), len(c["contacts"]["wall"]["xi"])))
    print("  walls:", ", ".join(c["walls"]["name"]))
    print("  functions:", ", ".join(c["functions"]["names"]))
    if "ledger" in c:
        print("  ledger: inserted", list(c["ledger"]["nInserted"]),
              "removed", list(c["ledger"]["nRemoved"]),
              "lost", list(c["ledger"].get("nLost", [])),
              "events", len(c["ledger"]["events"]["id"]))
    print("  demProperties hash", a["demPropertiesHash"], "|", a["program"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
