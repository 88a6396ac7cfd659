"""Bundled manifests (catalogs, lexicons, instruction files), installed as ``rgtools.manifests``."""
