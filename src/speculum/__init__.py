"""speculum: the classic illumination and shading pipeline, headless on the CPU."""
__version__ = "0.1.0"
