"""Helpers that let one scalar kernel serve both the time loop and the vectorised public functions.

The per-step cost of the simulation is dominated by Python overhead on tiny arrays (3-vectors,
two fins, one transom section): a numpy call on a 3-vector costs about 1 us, the same arithmetic
on Python floats tens of nanoseconds. The physics modules (``fins``, ``planing``) therefore write
each formula once, as a *scalar kernel* on Python floats (``math`` only, no checks), and

* the time loop calls the kernel directly (inputs are internal data, already valid);
* the public, vectorised function checks its arguments as before and then maps the same kernel
  over the broadcast arguments with :func:`apply_kernel`.

So there is no second copy of a formula to drift (issue 3, "Speed"; ``docs/performance.md``).

Compiled kernels (numba). The same functions are compiled for the time loop:

* :func:`jitable` marks a scalar kernel that compiled code may call. It returns the function
  itself, unchanged for Python callers (the public functions keep their exact semantics); with
  numba it is also registered for nopython mode (``numba.extending.register_jitable``).
* :func:`jit` makes an *entry point* (the cavity query, the load assembly, the RK4 step): with
  numba, ``numba.njit(cache=True)`` of the function; without, the function itself.

Numba is used when it imports and the environment variable ``SUPERCAV_JIT`` is not ``"0"``
(:data:`JIT_ENABLED`). With ``SUPERCAV_JIT=0`` every entry point runs as the pure-Python function
it is written as (same formulas, same errors; slower). Errors inside kernels are raised as
:class:`supercav_fmu.checks.RangeError`, whose message is built in Python by the same formatter as
:func:`supercav_fmu.checks.check_range`, so a compiled kernel stops with the same message.

The compiled code is cached on disk (``cache=True``), keyed by a hash of all the package's source
files (:func:`_source_fingerprint`), in ``$NUMBA_CACHE_DIR/supercav-<hash>`` or else
``$XDG_CACHE_HOME/supercav/numba-<hash>`` (default ``~/.cache``). Why not numba's own locations:
numba keys its cache by the path and modification time of the entry point's file only, so (a) a
change in a kernel of another module would not invalidate it and (b) every fresh extraction of the
FMU (which packs a copy of the package, unzipped by the importer into a new temporary folder)
would compile again (about 20 s). Keyed by the sources' hash, the source tree, an installed wheel
(read-only site-packages is fine: the cache is elsewhere) and every extracted FMU of the same
sources share one cache. The locator is registered in numba's list of cache locators
(``numba.core.caching.CacheImpl._locator_classes``, an internal of the pinned numba 0.68.1); if that
is unavailable or the directory is not writable, numba's own locators apply (``__pycache__``
beside the module, cleared by :func:`_invalidate_stale_cache` when the sources changed), and if
none works the entry point is compiled without a cache at every start (a warning says so).
"""

from __future__ import annotations

import glob
import hashlib
import math
import os
import warnings

import numpy as np

try:  # numba is a dependency (pyproject.toml); the pure-Python path remains for SUPERCAV_JIT=0
    import numba
    from numba.extending import register_jitable as _register_jitable
except ImportError:  # pragma: no cover - exercised only where numba is missing
    numba = None

#: True when the entry points are compiled with numba (numba importable, SUPERCAV_JIT != "0").
JIT_ENABLED = numba is not None and os.environ.get("SUPERCAV_JIT", "1").strip() != "0"

#: Said once when numba is missing and the pure-Python path was not asked for (SUPERCAV_JIT=0): an FMU host
#: venv without numba ran the 500 m run in 9.2 s instead of about 1 s, silently (new-user review, 2026-12-12).
NUMBA_MISSING = ("supercav_fmu: numba is not installed in this Python, so the time loop runs uncompiled "
                 "(the same results, about 10x slower); install the tested numba==0.68.1 for the documented "
                 "speed, or set SUPERCAV_JIT=0 to choose the pure-Python path without this warning")
if numba is None and os.environ.get("SUPERCAV_JIT", "1").strip() != "0":  # pragma: no cover - no numba here
    warnings.warn(NUMBA_MISSING, RuntimeWarning, stacklevel=2)

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _source_fingerprint() -> str:
    """Hash of the package's source files (the compiled kernels depend on all of them)."""
    digest = hashlib.sha256()
    for path in sorted(glob.glob(os.path.join(_PACKAGE_DIR, "*.py"))):
        with open(path, "rb") as handle:
            digest.update(os.path.basename(path).encode())
            digest.update(handle.read())
    return digest.hexdigest()[:16]


def _invalidate_stale_cache() -> None:
    """Remove the package's numba cache files in ``__pycache__`` when the sources changed.

    A marker file keeps the fingerprint of the sources the cache was built from. Best effort: a
    read-only tree (an installed wheel) keeps whatever is there (its sources do not change).
    """
    cache_dir = os.path.join(_PACKAGE_DIR, "__pycache__")
    marker = os.path.join(cache_dir, "supercav-numba-sources.txt")
    fingerprint = _source_fingerprint()
    try:
        with open(marker) as handle:
            if handle.read().strip() == fingerprint:
                return
    except OSError:
        pass
    try:
        os.makedirs(cache_dir, exist_ok=True)
        for path in glob.glob(os.path.join(cache_dir, "*.nbi")) + glob.glob(os.path.join(cache_dir, "*.nbc")):
            os.remove(path)
        with open(marker, "w") as handle:
            handle.write(fingerprint + "\n")
    except OSError:
        pass


def _cache_directory(fingerprint: str) -> str:
    """Where the compiled entry points of these sources are cached (module docstring)."""
    user_dir = os.environ.get("NUMBA_CACHE_DIR")
    if user_dir:
        return os.path.join(user_dir, f"supercav-{fingerprint}")
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "supercav", f"numba-{fingerprint}")


def _install_cache_locator() -> bool:
    """Register the source-hash cache locator for this package's functions (module docstring)."""
    try:
        from numba.core import caching

        base, locators = caching._CacheLocator, caching.CacheImpl._locator_classes
    except (ImportError, AttributeError):  # another numba: its own locators apply
        return False
    fingerprint = _source_fingerprint()
    directory = _cache_directory(fingerprint)
    package_prefix = _PACKAGE_DIR + os.sep

    class SourceHashCacheLocator(base):
        """numba cache locator: this package's functions in ``directory``, fresh while the sources'
        hash is unchanged."""

        def __init__(self, py_func):
            self._lineno = py_func.__code__.co_firstlineno

        def get_cache_path(self):
            return directory

        def get_source_stamp(self):
            return fingerprint

        def get_disambiguator(self):
            return str(self._lineno)

        @classmethod
        def from_function(cls, py_func, py_file):
            if not os.path.abspath(py_file).startswith(package_prefix):
                return None
            locator = cls(py_func)
            try:
                locator.ensure_cache_path()
            except OSError:  # not writable: numba's next locator
                return None
            return locator

    if not any(getattr(c, "__name__", "") == "SourceHashCacheLocator" and getattr(c, "_package", None) == _PACKAGE_DIR
               for c in locators):
        SourceHashCacheLocator._package = _PACKAGE_DIR
        locators.insert(0, SourceHashCacheLocator)
    return True


if JIT_ENABLED:
    _invalidate_stale_cache()
    _install_cache_locator()


def jitable(function):
    """Mark a scalar kernel callable from compiled code; returns ``function`` unchanged."""
    if JIT_ENABLED:
        _register_jitable(function)
    return function


def jit(function):
    """An entry point of compiled code: ``numba.njit(cache=True)(function)``, or ``function``.

    Without a usable cache location numba refuses ``cache=True``; the function is then compiled
    without a cache (a warning says so).
    """
    if not JIT_ENABLED:
        return function
    try:
        return numba.njit(cache=True)(function)
    except RuntimeError as error:  # "cannot cache function ...: no locator available"
        warnings.warn(f"supercav_fmu.fast_paths.jit: {function.__qualname__} compiled without a disk cache "
                      f"({error})", RuntimeWarning, stacklevel=2)
        return numba.njit(cache=False)(function)


def python_function(function):
    """The pure-Python form of an entry point (``py_func`` of a numba dispatcher)."""
    return getattr(function, "py_func", function)

_SCALAR_TYPES = (float, int, np.floating, np.integer)


def is_scalar(value) -> bool:
    """True for a Python/numpy real scalar or a 0-d array."""
    return isinstance(value, _SCALAR_TYPES) or (isinstance(value, np.ndarray) and value.ndim == 0)


def apply_kernel(kernel, *arguments, outputs: int = 1, **fixed):
    """Evaluate a scalar ``kernel(*arguments, **fixed)`` with numpy broadcasting over ``arguments``.

    Parameters
    ----------
    kernel : callable
        Pure function of Python floats returning a float (``outputs == 1``) or a tuple of
        ``outputs`` floats.
    *arguments : float or array_like
        Broadcast against each other (numpy rules).
    outputs : int
        Number of values the kernel returns.
    **fixed
        Non-broadcast keyword arguments (model names, options), passed unchanged.

    Returns
    -------
    float or ndarray, or a tuple of them when ``outputs > 1``
        A Python float when every argument is a scalar (the ``_scalar_or_array`` convention of the
        physics modules), otherwise arrays of the broadcast shape and dtype float.
    """
    if all(is_scalar(a) for a in arguments):
        result = kernel(*(float(a) for a in arguments), **fixed)
        if outputs == 1:
            return float(result)
        return tuple(float(r) for r in result)
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in arguments))
    shape = arrays[0].shape
    flat = [a.ravel().tolist() for a in arrays]
    values = [kernel(*row, **fixed) for row in zip(*flat)]
    if outputs == 1:
        return np.array(values, dtype=float).reshape(shape)
    columns = np.array(values, dtype=float).reshape(-1, outputs) if values else np.zeros((0, outputs))
    return tuple(columns[:, k].reshape(shape) for k in range(outputs))


@jitable
def cross3(a, b):
    """Cross product a x b of two 3-sequences of floats, as a tuple (the time loop's 3-vectors)."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def stack_components(*components):
    """Stack per-component results of :func:`apply_kernel` into vectors along a last axis.

    Floats give a 1-d array (the common 3-vector case, without numpy's broadcasting machinery);
    arrays are broadcast and stacked along a new last axis.
    """
    if all(type(c) is float for c in components):
        return np.array(components)
    return np.stack(np.broadcast_arrays(*components), axis=-1)


def finite_vector(value) -> bool:
    """Cheap test that a float array has only finite elements: its sum is finite.

    False does not prove a non-finite element (the sum of large finite values can overflow); the
    caller then runs the full check (``checks.check_finite``), which raises with the standard message
    or passes. Used to keep the public functions' checks of 3-vectors cheap.
    """
    return isinstance(value, np.ndarray) and value.dtype == np.float64 and math.isfinite(value.sum())


@jit
def all_finite(values) -> bool:
    """True if no element of the float array ``values`` is NaN or +-inf: exactly ``np.all(np.isfinite(values))``,
    compiled (the time loop's check of each new state). Unlike :func:`finite_vector` it has no false
    alarm on an overflowing sum, so it needs no full check behind it."""
    for value in values.flat:
        if not math.isfinite(value):
            return False
    return True


#: Status codes of :func:`brent_root`.
ROOT_CONVERGED, ROOT_NOT_CONVERGED, ROOT_NAN = 0, 1, 2


@jitable
def brent_root(f, low, high, arguments, xtol, rtol, maxiter):
    """Root of ``f(x, arguments)`` in a bracket [low, high] by Brent's method ([B73] ch. 4).

    The compiled counterpart of ``scipy.optimize.brentq`` (which compiled code cannot call):
    inverse quadratic interpolation or the secant step when it falls well inside the bracket,
    bisection otherwise, so the bracket shrinks at least as fast as by bisection every two steps.
    Converged when half the bracket is within ``(xtol + rtol |x|) / 2`` or ``f(x) == 0``.
    ``f(low)`` and ``f(high)`` must not have the same sign (the caller checks).

    Returns
    -------
    root : float
    status : int
        :data:`ROOT_CONVERGED`, :data:`ROOT_NOT_CONVERGED` (``maxiter`` steps) or :data:`ROOT_NAN`
        (``f`` returned nan at ``root``).

    References
    ----------
    [B73] R. P. Brent, *Algorithms for Minimization without Derivatives*, Prentice-Hall, 1973, ch. 4
          (procedure ``zero``).
    """
    a, b = low, high
    fa, fb = f(a, arguments), f(b, arguments)
    if math.isnan(fa):
        return a, ROOT_NAN
    if math.isnan(fb):
        return b, ROOT_NAN
    if fa == 0.0:
        return a, ROOT_CONVERGED
    if fb == 0.0:
        return b, ROOT_CONVERGED
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if (fb > 0.0) == (fc > 0.0):       # the root is not between b and c: c = a
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):              # b the best estimate
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 0.5 * (xtol + rtol * abs(b))
        m = 0.5 * (c - b)
        if abs(m) <= tol or fb == 0.0:
            return b, ROOT_CONVERGED
        if abs(e) < tol or abs(fa) <= abs(fb):
            d = e = m                      # bisection
        else:
            s = fb / fa
            if a == c:                     # secant
                p = 2.0 * m * s
                q = 1.0 - s
            else:                          # inverse quadratic interpolation
                q = fa / fc
                r = fb / fc
                p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            else:
                p = -p
            if 2.0 * p < min(3.0 * m * q - abs(tol * q), abs(e * q)):
                e = d
                d = p / q
            else:
                d = e = m
        a, fa = b, fb
        b += d if abs(d) > tol else (tol if m > 0.0 else -tol)
        fb = f(b, arguments)
        if math.isnan(fb):
            return b, ROOT_NAN
    return b, ROOT_NOT_CONVERGED
