"""Lighting: light sources, materials, the illumination models and the lighting equation."""
