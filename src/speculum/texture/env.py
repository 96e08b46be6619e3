"""Texture environment: GL_TEXTURE_ENV_MODE, OpenGL 2.1 table 3.22.

``apply_env(mode, components, frag, tex, env_color, out)`` combines the incoming fragment
colour Cf, Af with the filtered texel Ct, At (already expanded to RGBA at pack time:
L -> (L, L, L, 1), LA -> (L, L, L, A)) and the env colour Cc.  The result depends on the
base format ``components`` (1 LUMINANCE, 2 LUMINANCE_ALPHA, 3 RGB, 4 RGBA); "has alpha"
below means components 2 or 4:

    REPLACE   Cv = Ct                       Av = At if has alpha else Af
    MODULATE  Cv = Cf Ct                    Av = Af At if has alpha else Af
    DECAL     RGB:  Cv = Ct                 Av = Af
              RGBA: Cv = Cf (1 - At) + Ct At  Av = Af
              L, LA: undefined in GL; here (as in Mesa, and NV_texture_shader's
              definition) the fragment passes unchanged: Cv = Cf, Av = Af
    BLEND     Cv = Cf (1 - Ct) + Cc Ct      Av = Af At if has alpha else Af
    ADD       Cv = min(Cf + Ct, 1)          Av = Af At if has alpha else Af

(For L / LA, Ct is (Lt, Lt, Lt).)  Arithmetic in float64; ``out`` may be ``frag``.
An unknown mode leaves the fragment unchanged.
"""
from ..core.jit import kernel

ENV_MODULATE = 0
ENV_REPLACE = 1
ENV_DECAL = 2
ENV_BLEND = 3
ENV_ADD = 4

ENV_MODES = {
    "modulate": ENV_MODULATE,
    "replace": ENV_REPLACE,
    "decal": ENV_DECAL,
    "blend": ENV_BLEND,
    "add": ENV_ADD,
}
ENV_NAMES = {v: k for k, v in ENV_MODES.items()}


@kernel
def apply_env(mode, components, frag, tex, env_color, out):
    """Texture environment function (table 3.22); writes RGBA into ``out[0:4]``."""
    cf0 = float(frag[0])
    cf1 = float(frag[1])
    cf2 = float(frag[2])
    af = float(frag[3])
    ct0 = float(tex[0])
    ct1 = float(tex[1])
    ct2 = float(tex[2])
    at = float(tex[3])
    alpha = components == 2 or components == 4
    r, g, b, a = cf0, cf1, cf2, af
    if mode == ENV_REPLACE:
        r, g, b = ct0, ct1, ct2
        if alpha:
            a = at
    elif mode == ENV_MODULATE:
        r, g, b = cf0 * ct0, cf1 * ct1, cf2 * ct2
        if alpha:
            a = af * at
    elif mode == ENV_DECAL:
        if components == 3:
            r, g, b = ct0, ct1, ct2
        elif components == 4:
            k = 1.0 - at
            r, g, b = cf0 * k + ct0 * at, cf1 * k + ct1 * at, cf2 * k + ct2 * at
    elif mode == ENV_BLEND:
        r = cf0 * (1.0 - ct0) + float(env_color[0]) * ct0
        g = cf1 * (1.0 - ct1) + float(env_color[1]) * ct1
        b = cf2 * (1.0 - ct2) + float(env_color[2]) * ct2
        if alpha:
            a = af * at
    elif mode == ENV_ADD:
        r = min(cf0 + ct0, 1.0)
        g = min(cf1 + ct1, 1.0)
        b = min(cf2 + ct2, 1.0)
        if alpha:
            a = af * at
    out[0] = r
    out[1] = g
    out[2] = b
    out[3] = a
