"""The rgtools part annotator: a viser web app that splits object models into named parts.

Import-light: the selection maths (:mod:`annotator.selection`), the editing session
(:mod:`annotator.session`) and the geometric assists (:mod:`annotator.assists`) need only NumPy/SciPy;
viser is imported by :mod:`annotator.app` alone (``pip install 'rgtools[annotator]'``).
"""
