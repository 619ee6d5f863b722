"""ARTiS: one-shot action recognition in task space.

The C++ core lives in :mod:`artis._artis`; this package re-exports it and adds
pure-Python helpers (plotting, dataset utilities).
"""

from ._artis import *  # noqa: F401,F403
from ._artis import __version__  # noqa: F401
from .plots import plot_matches, plot_pr_curve, plot_similarity  # noqa: F401
from .online import recognize_online, render_overlay  # noqa: F401,E402
from .matching import match  # noqa: F401,E402
from .evaluation import evaluate_alignment, evaluate_with_baselines  # noqa: F401,E402
from .pipeline import evaluate_dataset, plot_summary  # noqa: F401,E402
