"""hybridflume: a hybrid numerical wave flume for coastal safety assessment."""

import os

# OpenMP threads waiting at a barrier sleep instead of spinning (libgomp spins by default):
# two runs side by side on the same cores then keep 48-59 % of their solo speed each instead
# of 4-28 %, and a run alone stays within its run-to-run scatter (benchmarks/two_at_once.py,
# benchmarks/README.md). Set before the compiled core loads; OMP_WAIT_POLICY in the
# environment overrides it.
os.environ.setdefault("OMP_WAIT_POLICY", "passive")

__version__ = "0.1.0"
