"""glTexEnv GL_TEXTURE_ENV_MODE GL_MODULATE / GL_REPLACE / GL_DECAL / GL_BLEND (with
GL_TEXTURE_ENV_COLOR) / GL_ADD, on RGB, RGBA and LUMINANCE textures, over smooth vertex
colours (with alpha, shown by blending over a white stripe) and over lit fragments.

Rows (48 px each) = texture (RGBA 8x8, RGB 8x8, LUMINANCE 8x8), columns (32 px) = env mode
MODULATE, REPLACE, DECAL, BLEND, ADD.  The fragment colour is a per-vertex gradient with
alpha 0.3..1.0; a white horizontal stripe behind every row shows the resulting alpha
(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).  GL_NEAREST, texel boundaries off pixel centres.
A last row of cells repeats MODULATE and BLEND on a lit quad.
"""
import numpy as np

SIZE = (160, 176)
DESCRIPTION = "texture environments MODULATE / REPLACE / DECAL / BLEND + env colour / ADD"


def quad(gl, x, y, w, h, colours):
    gl.glBegin(gl.GL_QUADS)
    for (dx, dy, s, t), c in zip(((0, 0, 0, 0), (w, 0, 1, 0), (w, h, 1, 1), (0, h, 0, 1)), colours):
        gl.glColor4f(*c)
        gl.glNormal3f(0.3 * (s - 0.5), 0.3 * (t - 0.5), 1.0)
        gl.glTexCoord2f(s + 0.0123, t + 0.0077)
        gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 160.0, 0.0, 176.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    yy, xx = np.mgrid[0:8, 0:8]
    rgba = np.zeros((8, 8, 4), np.uint8)
    rgba[..., 0] = 40 + xx * 30
    rgba[..., 1] = np.where((xx // 2 + yy // 2) % 2 == 0, 230, 20)
    rgba[..., 2] = 40 + yy * 30
    rgba[..., 3] = np.where((xx + yy) % 3 == 0, 60, 255 - yy * 20)
    rgb = np.ascontiguousarray(rgba[::-1, :, :3])
    lum = (30 + ((xx * 3 + yy * 5) % 8) * 30).astype(np.uint8)
    names = gl.glGenTextures(3)
    for name, fmt, data in zip(names, (gl.GL_RGBA, gl.GL_RGB, gl.GL_LUMINANCE), (rgba, rgb, lum)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)

    # white stripes behind each row
    gl.glColor3f(1.0, 1.0, 1.0)
    for r in range(4):
        gl.glBegin(gl.GL_QUADS)
        y = 176 - 44 * r - 26
        for x, yy_ in ((0, y), (160, y), (160, y + 8), (0, y + 8)):
            gl.glVertex2f(x, yy_)
        gl.glEnd()

    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.9, 0.3, 0.1, 0.6])
    modes = (gl.GL_MODULATE, gl.GL_REPLACE, gl.GL_DECAL, gl.GL_BLEND, gl.GL_ADD)
    cols = [(0.9, 0.2, 0.2, 0.3), (0.2, 0.9, 0.2, 0.6), (0.2, 0.2, 0.9, 1.0), (0.8, 0.8, 0.8, 0.8)]
    for r, name in enumerate(names):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        for c, mode in enumerate(modes):
            if mode == gl.GL_DECAL and r == 2:
                continue        # DECAL is undefined for LUMINANCE textures
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
            quad(gl, 32 * c + 2, 176 - 44 * r - 42, 28, 40, cols)

    # lit: MODULATE and BLEND with the RGBA texture
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.9, 0.7, 0.5, 0.7])
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    for c, mode in enumerate((gl.GL_MODULATE, gl.GL_BLEND, gl.GL_REPLACE)):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
        quad(gl, 32 * c + 2, 2, 28, 40, cols)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisable(gl.GL_BLEND)
