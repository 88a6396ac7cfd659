"""Imported by the forkserver (``rgtools.jobs`` preloads it): the forkserver dies with the run that started it.

Pool workers already die with their parent, the forkserver (:func:`rgtools.fileio.die_with_parent`); without
this, a SIGKILLed run leaves the forkserver and so its workers alive, holding the run's stdout/stderr.
"""

import multiprocessing

from rgtools.fileio import die_with_parent

if multiprocessing.parent_process() is None and __name__ != "__main__":  # never in the main process itself
    import sys

    if "multiprocessing.forkserver" in sys.modules and sys.argv[:1] == ["-c"]:
        die_with_parent()
