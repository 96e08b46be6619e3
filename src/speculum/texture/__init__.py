"""Texture mapping: images, mipmaps, samplers (wrap, nearest, bilinear, trilinear), tex env."""
