"""Run an FMI 2.0 Co-Simulation library through ctypes, with or without a function prefix.

Used by tests/test_fmu_symbols.py in its own process and as a script, so that libraries can be
loaded RTLD_GLOBAL into a fresh interpreter:

    python tests/support/fmi_ctypes_run.py [--global] '[[MODEL, LIBRARY, PREFIX, GUID], ...]'

prints, as JSON, each model's outputs after every step of its case in CASES. With --global every
library is first loaded with RTLD_GLOBAL, in the order given, before any is run.
"""

from __future__ import annotations

import ctypes
import json
import os
import sys

# model -> (Real inputs set at t = 0 by value reference, outputs read by value reference).
# Arm: constant torque near the gravity load; drive: saturation on joint 1, lag on joint 2
# (Tlag[2], vr 5, is a parameter); fault: (58) from tOnset = 0.5 s (vr 8, 9).
CASES = {
    "TwoLinkArm": ({20: 20.0, 21: 5.0}, [30, 31, 32, 33]),
    "HarmonicDrive": ({5: 0.05, 20: 60.0, 21: 5.0}, [30, 31, 32, 33, 40, 41]),
    "ActuatorFault": ({8: 0.5, 9: 0.5, 20: 10.0, 21: -4.0}, [30, 31, 32, 33]),
}
STEP = 1e-3
STEPS = 1000

ALLOCATE = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
FREE = ctypes.CFUNCTYPE(None, ctypes.c_void_p)


class Callbacks(ctypes.Structure):
    """fmi2CallbackFunctions without a logger (the FMUs accept a NULL logger)."""

    _fields_ = [("logger", ctypes.c_void_p), ("allocateMemory", ALLOCATE),
                ("freeMemory", FREE), ("stepFinished", ctypes.c_void_p),
                ("componentEnvironment", ctypes.c_void_p)]


_LIBC = ctypes.CDLL(None)
_LIBC.calloc.restype = ctypes.c_void_p
_LIBC.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
_LIBC.free.argtypes = [ctypes.c_void_p]
_KEEP = [ALLOCATE(lambda n, size: _LIBC.calloc(n, size)), FREE(lambda p: _LIBC.free(p))]


def run(library: str, prefix: str, model: str, guid: str) -> list[list[float]]:
    """The case of `model` through the functions `<prefix>fmi2...` of `library`."""
    lib = ctypes.CDLL(library)

    def fn(name: str, restype, *argtypes):
        f = getattr(lib, prefix + name)
        f.restype, f.argtypes = restype, list(argtypes)
        return f

    vr_array = ctypes.c_uint * 8
    real_array = ctypes.c_double * 8
    instantiate = fn("fmi2Instantiate", ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                     ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(Callbacks),
                     ctypes.c_int, ctypes.c_int)
    setup = fn("fmi2SetupExperiment", ctypes.c_int, ctypes.c_void_p, ctypes.c_int,
               ctypes.c_double, ctypes.c_double, ctypes.c_int, ctypes.c_double)
    enter = fn("fmi2EnterInitializationMode", ctypes.c_int, ctypes.c_void_p)
    leave = fn("fmi2ExitInitializationMode", ctypes.c_int, ctypes.c_void_p)
    set_real = fn("fmi2SetReal", ctypes.c_int, ctypes.c_void_p, vr_array, ctypes.c_size_t, real_array)
    get_real = fn("fmi2GetReal", ctypes.c_int, ctypes.c_void_p, vr_array, ctypes.c_size_t, real_array)
    do_step = fn("fmi2DoStep", ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)
    free_instance = fn("fmi2FreeInstance", None, ctypes.c_void_p)
    callbacks = Callbacks(None, _KEEP[0], _KEEP[1], None, None)
    inputs, outputs = CASES[model]
    c = instantiate(model.encode(), 1, guid.encode(), b"", ctypes.byref(callbacks), 0, 0)
    assert c, f"{prefix}fmi2Instantiate returned NULL"
    status = [setup(c, 0, 0.0, 0.0, 0, 0.0), enter(c),
              set_real(c, vr_array(*inputs), len(inputs), real_array(*inputs.values())), leave(c)]
    rows, out = [], real_array()
    for k in range(STEPS):
        status.append(do_step(c, k * STEP, STEP, 1))
        status.append(get_real(c, vr_array(*outputs), len(outputs), out))
        rows.append(list(out[:len(outputs)]))
    free_instance(c)
    assert set(status) == {0}, f"{model}: statuses {sorted(set(status))}"
    return rows


def main(argv: list[str]) -> None:
    load_global = argv[0] == "--global"
    runs = json.loads(argv[-1])  # [[model, library, prefix, guid], ...]
    if load_global:
        for _, library, _, _ in runs:
            ctypes.CDLL(library, mode=os.RTLD_GLOBAL)
    print(json.dumps({model: run(library, prefix, model, guid) for model, library, prefix, guid in runs}))


if __name__ == "__main__":
    main(sys.argv[1:])
