"""The rgtools part annotator: a viser web app that splits object models into named parts.

Import-light: the selection maths (:mod:`rgtools.annotator.selection`), the editing session
(:mod:`rgtools.annotator.session`) and the geometric assists (:mod:`rgtools.annotator.assists`) need only NumPy/SciPy;
viser is imported by :mod:`rgtools.annotator.app` alone (``pip install 'rgtools[annotator]'``).
"""
