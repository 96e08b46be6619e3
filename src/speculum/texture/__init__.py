"""Texture mapping: images, mipmaps, samplers (wrap, nearest, bilinear, trilinear), tex env."""
from .env import ENV_ADD, ENV_BLEND, ENV_DECAL, ENV_MODES, ENV_MODULATE, ENV_REPLACE, apply_env  # noqa: F401
from .sampler import sample_texture, sample_texture_batch, sample_texture_reference  # noqa: F401
from .texture import Texture, pack_textures  # noqa: F401

__all__ = ["Texture", "pack_textures", "sample_texture", "sample_texture_batch",
           "sample_texture_reference", "apply_env", "ENV_MODES"]
