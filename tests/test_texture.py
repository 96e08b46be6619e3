"""Texture: images, mipmaps, the sampler kernel (vs closed forms and the NumPy reference),
wrap modes, lambda / level selection, the texture environment (GL 2.1 table 3.22)."""
import numpy as np
import pytest

from speculum.texture import Texture, pack_textures
from speculum.texture import env as E
from speculum.texture import sampler as S
from speculum.texture.texture import downsample

RNG = np.random.default_rng(1234)


def ksample(tex, s, t, dsdx=0.0, dtdx=0.0, dsdy=0.0, dtdy=0.0, index=0, pack=None):
    """The compiled sampler over arrays (always float64 arrays: one specialisation)."""
    if pack is None:
        pack = pack_textures([tex])
    a = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (s, t, dsdx, dtdx, dsdy, dtdy)))
    a = [np.ascontiguousarray(x.reshape(-1)) for x in a]
    out = np.zeros((a[0].size, 4))
    S.sample_texture_batch(*pack, index, *a, out)
    return out


def grid(w, h, c=4, seed=0):
    return np.random.default_rng(seed).random((h, w, c)).astype(np.float32)


# -- filtering ------------------------------------------------------------------------

def test_nearest_texel_centres_and_borders():
    img = grid(5, 3)
    tex = Texture(img, filter="nearest", wrap="clamp", origin="lower")
    i, j = np.meshgrid(np.arange(5), np.arange(3))
    i, j = i.ravel(), j.ravel()
    expect = img[j, i]
    for du, dv in ((0.5, 0.5), (1e-6, 1e-6), (1 - 1e-6, 1 - 1e-6), (1e-6, 1 - 1e-6)):
        got = ksample(tex, (i + du) / 5, (j + dv) / 3)
        np.testing.assert_allclose(got, expect, atol=1e-7)


def test_bilinear_between_four_texels_and_closed_form():
    img = grid(6, 4, seed=1)
    tex = Texture(img, filter="bilinear", wrap="clamp", origin="lower")
    # the corner shared by texels (i, j), (i+1, j), (i, j+1), (i+1, j+1)
    for i, j in ((0, 0), (2, 1), (4, 2)):
        got = ksample(tex, (i + 1) / 6, (j + 1) / 4)[0]
        np.testing.assert_allclose(got, img[j:j + 2, i:i + 2].mean(axis=(0, 1)), atol=1e-6)
    # closed form at random interior points
    s = RNG.uniform(0.5 / 6, 5.5 / 6, 300)
    t = RNG.uniform(0.5 / 4, 3.5 / 4, 300)
    u, v = s * 6 - 0.5, t * 4 - 0.5
    i0, j0 = np.floor(u).astype(int), np.floor(v).astype(int)
    a, b = (u - i0)[:, None], (v - j0)[:, None]
    i1, j1 = np.minimum(i0 + 1, 5), np.minimum(j0 + 1, 3)
    expect = ((1 - a) * (1 - b) * img[j0, i0] + a * (1 - b) * img[j0, i1]
              + (1 - a) * b * img[j1, i0] + a * b * img[j1, i1])
    np.testing.assert_allclose(ksample(tex, s, t), expect, atol=1e-6)


@pytest.mark.parametrize("wrap, s, texel", [
    ("repeat", -0.25, 3), ("repeat", 1.25, 1), ("repeat", -1.9, 0), ("repeat", 2.99, 3),
    ("clamp", -0.25, 0), ("clamp", 1.25, 3),
    ("mirrored_repeat", -0.25, 1), ("mirrored_repeat", 1.25, 3), ("mirrored_repeat", -0.6, 2),
    ("mirrored_repeat", 2.1, 0), ("mirrored_repeat", 1.9, 0),
    ("clamp_gl", -0.25, 0), ("clamp_gl", 1.25, 3), ("clamp_gl", 1.0, 3),
])
def test_wrap_nearest(wrap, s, texel):
    lum = np.array([[0.1, 0.2, 0.3, 0.4]], dtype=np.float32)
    tex = Texture(lum, filter="nearest", wrap=wrap)
    assert ksample(tex, s, 0.5)[0, 0] == pytest.approx(lum[0, texel], abs=1e-7)


def test_wrap_linear_edges_and_border():
    lum = np.array([[0.1, 0.2, 0.3, 0.4]], dtype=np.float32)
    red = (1.0, 0.0, 0.0, 1.0)
    kw = dict(filter="bilinear", border_color=red)
    # at s = 0: repeat blends the last and first texel, clamp_to_edge gives the first,
    # legacy clamp blends the first texel with the border colour
    got = ksample(Texture(lum, wrap="repeat", **kw), 0.0, 0.5)[0]
    np.testing.assert_allclose(got, [0.25, 0.25, 0.25, 1.0], atol=1e-6)
    got = ksample(Texture(lum, wrap="clamp", **kw), [0.0, -0.3, 1.0, 1.4], 0.5)
    np.testing.assert_allclose(got[:, 0], [0.1, 0.1, 0.4, 0.4], atol=1e-6)
    got = ksample(Texture(lum, wrap="clamp_gl", **kw), [0.0, -5.0, 1.0], 0.5)
    np.testing.assert_allclose(got, [[0.55, 0.05, 0.05, 1.0], [0.55, 0.05, 0.05, 1.0],
                                     [0.7, 0.2, 0.2, 1.0]], atol=1e-6)
    # mirrored: s = -0.25 reads like s = 0.25 (the centre between texels 0 and 1)
    got = ksample(Texture(lum, wrap="mirrored_repeat", **kw), [-0.25, 1.25], 0.5)
    np.testing.assert_allclose(got[:, 0], [0.15, 0.35], atol=1e-6)
    # wrap_s / wrap_t separately
    img = grid(4, 4, seed=3)
    tex = Texture(img, filter="nearest", wrap_s="repeat", wrap_t="clamp", origin="lower")
    np.testing.assert_allclose(ksample(tex, -0.1, -0.1)[0], img[0, 3], atol=1e-7)


# -- kernel vs NumPy reference ---------------------------------------------------------

def test_kernel_matches_reference():
    mins = list(S.FILTER_NEAREST_MIPMAP_NEAREST + np.arange(4)) + [S.FILTER_NEAREST, S.FILTER_LINEAR]
    wraps = ["repeat", "clamp", "mirrored_repeat", "clamp_gl"]
    texs = []
    for k, mn in enumerate(mins):
        for mag in (S.FILTER_NEAREST, S.FILTER_LINEAR):
            w, h = [(8, 8), (5, 3), (16, 4), (7, 9)][k % 4]
            c = 1 + (k + mag) % 4
            texs.append(Texture(grid(w, h, c, seed=k), min_filter=int(mn), mag_filter=mag,
                                wrap_s=wraps[k % 4], wrap_t=wraps[(k + 1 + mag) % 4],
                                border_color=(0.2, 0.9, 0.4, 0.7)))
    pack = pack_textures(texs)
    n = 400
    s = RNG.uniform(-2.0, 3.0, n)
    t = RNG.uniform(-2.0, 3.0, n)
    scale = 2.0 ** RNG.uniform(-6, 2, (4, n)) / 8  # from magnification to 1/32 texel per pixel
    d = scale * RNG.choice([-1.0, 1.0], (4, n))
    d[:, :20] = 0.0  # rho = 0
    for idx, tex in enumerate(texs):
        got = ksample(None, s, t, *d, index=idx, pack=pack)
        ref = S.sample_texture_reference(tex, s, t, *d)
        np.testing.assert_allclose(got, ref, atol=2e-6, err_msg=repr(tex))
    # the scalar entry point agrees with the batch one
    out = np.zeros(4)
    S.sample_texture(*pack, 3, s[0], t[0], d[0, 0], d[1, 0], d[2, 0], d[3, 0], out)
    np.testing.assert_allclose(out, S.sample_texture_reference(texs[3], s[0], t[0], *d[:, 0]), atol=2e-6)


# -- mipmaps and lambda ----------------------------------------------------------------

def test_mip_chain_sizes_and_box_filter():
    img = grid(8, 4, seed=5)
    tex = Texture(img, origin="lower")
    lv = tex.mipmaps()
    assert [l.shape[:2] for l in lv] == [(4, 8), (2, 4), (1, 2), (1, 1)]
    for a, b in zip(lv[:-1], lv[1:]):
        h, w = b.shape[:2]
        fold = a[:2 * h, :2 * w].reshape(h, 2, w, 2, 4).mean(axis=(1, 3)) if a.shape[0] > 1 else \
            a.reshape(1, w, 2, 4).mean(axis=2)
        np.testing.assert_allclose(b, fold, atol=1e-6)
    # odd sizes: floor(size / 2), area-weighted box keeps the mean
    lv = Texture(grid(5, 3, seed=6)).mipmaps()
    assert [l.shape[:2] for l in lv] == [(3, 5), (1, 2), (1, 1)]
    for a, b in zip(lv[:-1], lv[1:]):
        np.testing.assert_allclose(b.mean(axis=(0, 1)), a.mean(axis=(0, 1)), atol=1e-6)
    # built lazily: a non-mipmap filter packs only level 0
    t2 = Texture(grid(8, 8), filter="bilinear")
    assert len(t2.levels) == 1 and len(t2._levels) == 1
    _, levels, info, _ = pack_textures([t2, tex])
    assert info[0, S.INFO_NLEVELS] == 1 and info[1, S.INFO_NLEVELS] == 4
    assert levels[1, 0].tolist() == [64, 8, 4] and levels[1, 3].tolist() == [64 + 32 + 8 + 2, 1, 1]
    assert downsample(np.ones((1, 1, 3), np.float32)).shape == (1, 1, 3)


def test_lambda_level_selection():
    img = grid(16, 16, seed=7)
    tex = Texture(img, filter="nearest_mipmap_nearest", origin="lower")
    lv = tex.mipmaps()
    s, t = 0.3, 0.6
    for texels_per_pixel, level in ((1, 0), (4, 2), (2, 1), (100, 4)):
        got = ksample(tex, s, t, texels_per_pixel / 16, 0.0, 0.0, texels_per_pixel / 16)[0]
        n = lv[level].shape[0]
        exp = lv[level][int(t * n), int(s * n)]
        np.testing.assert_allclose(got, exp, atol=1e-7, err_msg=f"{texels_per_pixel} -> {level}")
    # trilinear at lambda 1.5 blends levels 1 and 2 half-half (s = t = 1/2: the 2x2 centre)
    tri = Texture(img, filter="trilinear", origin="lower")
    d = 2 ** 1.5 / 16
    got = ksample(tri, 0.5, 0.5, d, 0.0, 0.0, d)[0]
    exp = 0.5 * lv[1][3:5, 3:5].mean(axis=(0, 1)) + 0.5 * lv[2][1:3, 1:3].mean(axis=(0, 1))
    np.testing.assert_allclose(got, exp, atol=1e-6)
    # the c = 0.5 rule: mag LINEAR with min NEAREST_MIPMAP_*: lambda 0.3 still magnifies
    # (bilinear on level 0), while min LINEAR/NEAREST_MIPMAP... with c = 0 minifies
    s, t = 0.26, 0.41
    d = 2 ** 0.3 / 16
    bil = ksample(Texture(img, filter="bilinear", origin="lower"), s, t)[0]
    near = ksample(Texture(img, filter="nearest", origin="lower"), s, t)[0]
    assert not np.allclose(bil, near)
    got = ksample(Texture(img, min_filter="nearest_mipmap_nearest", mag_filter="linear",
                          origin="lower"), s, t, d, 0, 0, d)[0]
    np.testing.assert_allclose(got, bil, atol=1e-6)
    got = ksample(Texture(img, min_filter="nearest_mipmap_nearest", mag_filter="nearest",
                          origin="lower"), s, t, d, 0, 0, d)[0]
    np.testing.assert_allclose(got, near, atol=1e-6)
    # the larger of the x and y scale factors counts
    got = ksample(tex, 0.3, 0.6, 1 / 16, 0.0, 0.0, 4 / 16)[0]
    np.testing.assert_allclose(got, lv[2][int(0.6 * 4), int(0.3 * 4)], atol=1e-7)


# -- image input -----------------------------------------------------------------------

def test_origin_upper_and_lower():
    img = np.zeros((2, 1, 3), np.float32)
    img[0] = (1, 0, 0)  # row 0: red
    img[1] = (0, 0, 1)  # row 1: blue
    up = Texture(img, filter="nearest")
    lo = Texture(img, filter="nearest", origin="lower")
    np.testing.assert_allclose(ksample(up, 0.5, 0.25)[0], [0, 0, 1, 1])  # bottom row
    np.testing.assert_allclose(ksample(up, 0.5, 0.75)[0], [1, 0, 0, 1])
    np.testing.assert_allclose(ksample(lo, 0.5, 0.25)[0], [1, 0, 0, 1])
    assert np.array_equal(up.image[0], img[1])


def test_scaling_and_component_expansion(tmp_path):
    t8 = Texture(np.array([[0, 128, 255]], np.uint8))
    np.testing.assert_allclose(t8.image[0, :, 0], [0, 128 / 255, 1], atol=1e-7)
    tf = Texture(np.array([[0.0, 0.5, 1.5, -1.0]]))
    np.testing.assert_allclose(tf.image[0, :, 0], [0, 0.5, 1, 0])
    assert Texture(np.array([[0, 1]])).image[0, 1, 0] == 1.0
    lum = np.array([[0.25]], np.float32)
    la = np.array([[[0.25, 0.5]]], np.float32)
    rgb3 = np.array([[[0.1, 0.2, 0.3]]], np.float32)
    texels, _, info, _ = pack_textures([Texture(lum), Texture(la), Texture(rgb3)])
    np.testing.assert_allclose(texels, [[0.25, 0.25, 0.25, 1], [0.25, 0.25, 0.25, 0.5],
                                        [0.1, 0.2, 0.3, 1]], atol=1e-7)
    assert info[:, S.INFO_COMPONENTS].tolist() == [1, 2, 3]
    assert not Texture(lum).has_alpha and Texture(la).has_alpha
    assert not Texture(np.ones((2, 2, 4))).has_alpha
    # files and PIL images (row 0 = top)
    from PIL import Image
    arr = (RNG.random((3, 4, 4)) * 255).astype(np.uint8)
    path = tmp_path / "t.png"
    Image.fromarray(arr, "RGBA").save(path)
    for src in (path, str(path), Image.open(path)):
        t = Texture(src)
        assert t.components == 4
        np.testing.assert_allclose(t.image, arr[::-1] / 255.0, atol=1e-7)
    assert Texture(Image.fromarray(arr[..., 0], "L")).components == 1


def test_state_names_and_codes():
    t = Texture(np.ones((2, 2)), filter="trilinear", wrap="clamp", env="blend")
    assert (t.min_filter, t.mag_filter) == (S.FILTER_LINEAR_MIPMAP_LINEAR, S.FILTER_LINEAR)
    assert t.wrap_s == t.wrap_t == S.WRAP_CLAMP_TO_EDGE and t.env_mode == E.ENV_BLEND
    t = Texture(np.ones((2, 2)), filter="nearest", min_filter="GL_LINEAR_MIPMAP_NEAREST",
                wrap_s="clamp_gl", wrap_t="mirrored_repeat", env="add")
    assert (t.min_filter, t.mag_filter) == (S.FILTER_LINEAR_MIPMAP_NEAREST, S.FILTER_NEAREST)
    assert (t.wrap_s, t.wrap_t, t.env_mode) == (S.WRAP_CLAMP, S.WRAP_MIRRORED_REPEAT, E.ENV_ADD)
    t.min_filter = S.FILTER_NEAREST
    assert len(t.levels) == 1
    for kw in (dict(filter="cubic"), dict(wrap="border"), dict(env="combine"),
               dict(mag_filter="linear_mipmap_linear"), dict(origin="middle")):
        with pytest.raises(ValueError):
            Texture(np.ones((2, 2)), **kw)


def test_empty_pack_and_bad_index():
    texels, levels, info, params = pack_textures([])
    assert texels.shape == (1, 4) and levels.shape == (1, 16, 3)
    assert info.shape == (1, 8) and params.shape == (1, 8)
    assert texels.dtype == np.float32 and levels.dtype == np.int64 and info.dtype == np.int64
    assert not texels.any() and not info.any()
    got = ksample(None, 0.5, 0.5, pack=(texels, levels, info, params))
    np.testing.assert_allclose(got[0], [1, 1, 1, 1])


@pytest.mark.parametrize("image, match", [
    (np.zeros((0, 4)), "empty"),
    (np.zeros((2, 2, 5)), "components"),
    (np.array([[0.5, np.nan]]), "finite"),
    (np.zeros((2, 2, 2, 2)), "shape"),
    (np.zeros((1, 16385), np.uint8), "16384"),
    (np.array([[0, 200]]), "uint8"),
    (np.array([["a"]]), "numeric"),
])
def test_bad_images(image, match):
    with pytest.raises(ValueError, match=match):
        Texture(image)


def test_unreadable_path(tmp_path):
    missing = tmp_path / "no_such.png"
    with pytest.raises(ValueError, match="no_such.png"):
        Texture(missing)
    junk = tmp_path / "junk.png"
    junk.write_text("not an image")
    with pytest.raises(ValueError, match="junk.png"):
        Texture(str(junk))


# -- texture environment ----------------------------------------------------------------

def gl_env(mode, comps, cf, ct, cc):
    """GL 2.1 table 3.22, written out per base format."""
    Cf, Af, Ct, At, Cc = cf[:3], cf[3], ct[:3], ct[3], cc[:3]
    if comps in (1, 2):
        Ct = np.repeat(ct[0], 3)  # Lt
    alpha = comps in (2, 4)
    if mode == "replace":
        return np.r_[Ct, At if alpha else Af]
    if mode == "modulate":
        return np.r_[Cf * Ct, Af * At if alpha else Af]
    if mode == "decal":
        if comps == 3:
            return np.r_[Ct, Af]
        if comps == 4:
            return np.r_[Cf * (1 - At) + Ct * At, Af]
        return cf  # undefined in GL; Mesa passes the fragment through
    if mode == "blend":
        return np.r_[Cf * (1 - Ct) + Cc * Ct, Af * At if alpha else Af]
    if mode == "add":
        return np.r_[np.minimum(Cf + Ct, 1), Af * At if alpha else Af]
    raise AssertionError(mode)


@pytest.mark.parametrize("mode", sorted(E.ENV_MODES))
def test_env_modes_against_gl_table(mode):
    out = np.zeros(4)
    for comps in (1, 2, 3, 4):
        for _ in range(20):
            cf, ct, cc = RNG.random(4), RNG.random(4), RNG.random(4)
            # texels as packed: L -> (L, L, L, 1), LA -> (L, L, L, A), RGB -> alpha 1
            if comps in (1, 2):
                ct[1:3] = ct[0]
            if comps in (1, 3):
                ct[3] = 1.0
            E.apply_env(E.ENV_MODES[mode], comps, cf, ct, cc, out)
            np.testing.assert_allclose(out, gl_env(mode, comps, cf, ct, cc), atol=1e-12,
                                       err_msg=f"{mode} components={comps}")
    # in place (out is frag)
    frag = np.array([0.9, 0.8, 0.7, 0.6])
    exp = gl_env(mode, 4, frag.copy(), np.array([0.5, 0.6, 0.7, 0.5]), np.zeros(4))
    E.apply_env(E.ENV_MODES[mode], 4, frag, np.array([0.5, 0.6, 0.7, 0.5]), np.zeros(4), frag)
    np.testing.assert_allclose(frag, exp, atol=1e-12)
