"""Bundled prompt templates and their JSON schemas, installed as ``rgtools.prompts``."""
