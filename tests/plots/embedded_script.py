"""The text `rocketsim` feeds to python3 on stdin for an embedded plot script (the way
apps/python_scripts.cpp writes it): one first line that creates each helper module of
plots/ from its source (types.ModuleType, registered in sys.modules), then the script.
The plot tests run scripts this way to check them without the plots/ directory on
sys.path; the binary's own feeding is checked by the tests that run `rocketsim`."""

import os

PLOTS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                      "plots"))
# The embedded helper modules, in dependency order (as kModules in apps/python_scripts.cpp).
MODULES = ("plot_common", "plot_run_helpers", "plot_run_trajectory", "plot_run_fdi",
           "plot_run_zoom")


def bytes_literal(data):
    """data (bytes) as a Python bytes literal: printable ASCII kept, other bytes as \\xHH."""
    out = []
    for b in data:
        out.append(chr(b) if 0x20 <= b < 0x7f and b not in (0x5c, 0x22) else "\\x%02x" % b)
    return 'b"' + "".join(out) + '"'


def stdin_program(script):
    """The prelude line and the text of the script file `script`."""
    prelude = "import sys as _rs_sys, types as _rs_types"
    for name in MODULES:
        with open(os.path.join(PLOTS, name + ".py"), "rb") as f:
            src = f.read()
        prelude += ("; _rs_m = _rs_types.ModuleType('%s'); _rs_sys.modules['%s'] = _rs_m; "
                    "exec(compile(%s.decode('utf-8'), '<embedded plots/%s.py>', 'exec'), "
                    "_rs_m.__dict__)" % (name, name, bytes_literal(src), name))
    prelude += "; del _rs_sys, _rs_types, _rs_m\n"
    with open(script) as f:
        return prelude + f.read()
