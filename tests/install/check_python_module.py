"""dsn~python-install~1: the installed Python module, run from the install prefix alone.

Usage: python3 check_python_module.py PREFIX. It must be the module under PREFIX, find the
conformance vectors installed beside it, and pass them with the oracle as the implementation.
"""
import os
import sys

import andi

prefix = os.path.realpath(sys.argv[1])
module = os.path.realpath(andi.__file__)
if not module.startswith(prefix + os.sep):
    sys.exit("imported %s, not the module installed under %s" % (module, prefix))
vectors = os.path.join(prefix, "share", "andi", "vectors")
if os.path.realpath(andi.vectors_dir) != vectors:
    sys.exit("andi.vectors_dir is %s, expected the installed %s" % (andi.vectors_dir, vectors))
report = andi.conform("eq14", lambda inputs: andi.eval("eq14", inputs))
if not report["ok"] or report["vectors"] < 20:
    sys.exit("andi.conform over the installed vectors: " + report["summary"])
print("python module %s, vectors %s: %s" % (module, andi.vectors_dir, report["summary"].splitlines()[0]))
