"""glTexImage2D with GL_RGB, GL_RGBA and GL_LUMINANCE GL_UNSIGNED_BYTE numpy data;
GL_TEXTURE_MIN/MAG_FILTER GL_NEAREST and GL_LINEAR; several texture objects
(glGenTextures(n) / glBindTexture switching); glDeleteTextures.

3x2 cells of 48x48 px, unlit white quads with GL_REPLACE:
  row 0: RGB 8x8 magnified NEAREST, the same texture LINEAR, RGBA 8x8 LINEAR blended over a
         grey rectangle (alpha from the texture)
  row 1: LUMINANCE 8x8 NEAREST, RGB 32x32 minified to ~20 px with GL_LINEAR and GL_NEAREST
         (min filter) -- texture coordinates carry a small offset so that no sample falls on
         a texel boundary
"""
import numpy as np

SIZE = (144, 96)
DESCRIPTION = "RGB / RGBA / LUMINANCE textures, NEAREST and LINEAR, magnified and minified"


def make(gl, name, fmt, w, h, data, min_f, mag_f):
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_f)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_f)


def quad(gl, x0, y0, x1, y1, s0=0.0, t0=0.0, s1=1.0, t1=1.0):
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(s0, t0)
    gl.glVertex2f(x0, y0)
    gl.glTexCoord2f(s1, t0)
    gl.glVertex2f(x1, y0)
    gl.glTexCoord2f(s1, t1)
    gl.glVertex2f(x1, y1)
    gl.glTexCoord2f(s0, t1)
    gl.glVertex2f(x0, y1)
    gl.glEnd()


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 144.0, 0.0, 96.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)

    yy, xx = np.mgrid[0:8, 0:8]
    rgb = np.zeros((8, 8, 3), np.uint8)
    rgb[..., 0] = xx * 36
    rgb[..., 1] = yy * 36
    rgb[..., 2] = np.where((xx + yy) % 2 == 0, 220, 30)
    rgba = np.zeros((8, 8, 4), np.uint8)
    rgba[..., :3] = rgb[::-1]
    rgba[..., 3] = (xx * 255 // 7).astype(np.uint8)
    lum = ((xx * 7 + yy * 13) % 16 * 17).astype(np.uint8)
    y2, x2 = np.mgrid[0:32, 0:32]
    big = np.zeros((32, 32, 3), np.uint8)
    big[..., 0] = np.where((x2 // 2 + y2 // 2) % 2 == 0, 255, 0)
    big[..., 1] = x2 * 8
    big[..., 2] = np.where((x2 // 4) % 2 == 0, 200, 40)

    names = gl.glGenTextures(5)
    N, L = gl.GL_NEAREST, gl.GL_LINEAR
    make(gl, names[0], gl.GL_RGB, 8, 8, rgb, N, N)
    make(gl, names[1], gl.GL_RGB, 8, 8, rgb, L, L)
    make(gl, names[2], gl.GL_RGBA, 8, 8, rgba, L, L)
    make(gl, names[3], gl.GL_LUMINANCE, 8, 8, lum, N, N)
    make(gl, names[4], gl.GL_RGB, 32, 32, big, L, L)

    gl.glColor3f(0.5, 0.5, 0.5)
    quad(gl, 100.0, 60.0, 140.0, 70.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    quad(gl, 4, 52, 44, 92)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    quad(gl, 52, 52, 92, 92)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[2])
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(gl, 100, 52, 140, 92)
    gl.glDisable(gl.GL_BLEND)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[3])
    quad(gl, 4, 4, 44, 44)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[4])
    quad(gl, 52, 12, 73, 33, 0.0071, 0.0123, 1.0071, 1.0123)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    quad(gl, 100, 12, 121, 33, 0.0071, 0.0123, 1.0071, 1.0123)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDeleteTextures(names)
