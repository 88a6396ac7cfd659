"""rgtools: reasoning-grasping datasets in the GraspNet-1Billion layout, and the models that consume them.

Importing the package is cheap: heavy dependencies (torch, viser, open3d, ray) load only in the stage
modules that need them.
"""

__version__ = "0.1.0"
