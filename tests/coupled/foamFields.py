"""Minimal readers of OpenFOAM ASCII output for the coupled checks:
lagrangian IOFields and the internal field of volFields."""
import os
import re


def latestTime(case):
    """Name of the latest time directory (not 0)."""
    times = []
    for name in os.listdir(case):
        try:
            value = float(name)
        except ValueError:
            continue
        if value > 0 and os.path.isdir(os.path.join(case, name)):
            times.append((value, name))
    if not times:
        raise SystemExit(f"no time directory in {case}")
    return max(times)[1]


def _values(text):
    """Values of an ASCII list body: floats or tuples of floats."""
    body = text[text.index("(") + 1:text.rindex(")")]
    if "(" in body:
        return [tuple(float(x) for x in t.split())
                for t in re.findall(r"\(([^()]*)\)", body)]
    return [float(x) for x in body.split()]


def readField(path):
    """A lagrangian field file (N followed by a list)."""
    with open(path) as f:
        text = f.read()
    text = text[text.index("}") + 1:]
    u = re.search(r"\n\s*(\d+)\s*\{([^}]*)\}", text)
    if u is not None:
        value = _values("(" + u.group(2) + ")")
        return [value[0] if len(value) == 1 else tuple(value)]*int(u.group(1))
    m = re.search(r"\n\s*(\d+)\s*\(", text)
    if m is None:
        raise SystemExit(f"{path}: no ASCII list (write in ascii)")
    return _values(text[m.end() - 1:])


def readInternalField(path):
    """The internal field of a volField: a list, or N copies of a
    uniform value (N not known here: a single value is returned)."""
    with open(path) as f:
        text = f.read()
    i = text.index("internalField")
    rest = text[i:]
    if rest.split()[1] == "uniform":
        value = rest[len("internalField"):rest.index(";")].replace("uniform", "")
        value = value.strip()
        if value.startswith("("):
            return [tuple(float(x) for x in value.strip("()").split())]
        return [float(value)]
    m = re.search(r"\n\s*(\d+)\s*\(", rest)
    end = rest.index("boundaryField")
    return _values(rest[m.end() - 1:end])


def momentumImbalance(logFile):
    """Largest |gained - lost| / max(|gained|) over the fluid steps of a
    twoWay log ('momentum exchange' lines), and the number of steps."""
    vec = r"\(([^)]*)\)"
    worst, scale, n = 0.0, 0.0, 0
    with open(logFile) as f:
        for line in f:
            if "momentum exchange" not in line:
                continue
            g, l = [tuple(float(x) for x in v.split()) for v in re.findall(vec, line)]
            worst = max(worst, max(abs(a - b) for a, b in zip(g, l)))
            scale = max(scale, max(abs(a) for a in g))
            n += 1
    return (worst/scale if scale > 0 else 0.0), n
