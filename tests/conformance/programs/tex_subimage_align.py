"""glTexSubImage2D and glPixelStorei(GL_UNPACK_ALIGNMENT).

  left    a 5x3 RGB texture (odd width: 15-byte rows) uploaded with GL_UNPACK_ALIGNMENT 1
  middle  the same pixels uploaded with the default alignment 4 from a buffer whose rows are
          padded to 16 bytes (raw bytes)
  right   an 8x8 RGBA texture, then glTexSubImage2D replaces a 3x5 block at (4, 2) (odd
          width again, alignment 1) and a 2x2 block of the RGB-format data at (1, 5)
GL_NEAREST magnification on 40x40 quads (texel boundaries off pixel centres).
"""
import numpy as np

SIZE = (144, 56)
DESCRIPTION = "glTexSubImage2D, unpack alignment 1 vs 4 with odd-width RGB data"


def quad(gl, x, y, w, h):
    gl.glBegin(gl.GL_QUADS)
    for dx, dy, s, t in ((0, 0, 0, 0), (w, 0, 1, 0), (w, h, 1, 1), (0, h, 0, 1)):
        gl.glTexCoord2f(s + 0.0031, t + 0.0047)
        gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


def nearest(gl):
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)


def draw(gl, glu, glut):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 144.0, 0.0, 56.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    odd = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0], [255, 0, 255]],
                    [[0, 255, 255], [255, 255, 255], [90, 90, 90], [255, 128, 0], [0, 128, 255]],
                    [[128, 0, 255], [0, 90, 0], [160, 40, 40], [40, 40, 160], [220, 220, 120]]],
                   np.uint8)
    names = gl.glGenTextures(3)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)

    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[0])
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 5, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, odd)
    nearest(gl)
    quad(gl, 4, 8, 40, 40)

    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    padded = np.zeros((3, 16), np.uint8)
    padded[:, :15] = odd.reshape(3, 15)
    padded[:, 15] = 77
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[1])
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 5, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    padded.tobytes())
    nearest(gl)
    quad(gl, 52, 8, 40, 40)

    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    yy, xx = np.mgrid[0:8, 0:8]
    base = np.zeros((8, 8, 4), np.uint8)
    base[..., 0] = xx * 32
    base[..., 1] = 60
    base[..., 2] = yy * 32
    base[..., 3] = 255
    gl.glBindTexture(gl.GL_TEXTURE_2D, names[2])
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, base)
    nearest(gl)
    patch = np.ascontiguousarray(np.transpose(odd, (1, 0, 2)))          # 3 wide, 5 high
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 2, 3, 5, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, patch)
    small = np.array([[[250, 250, 250], [10, 10, 10]], [[10, 10, 10], [250, 250, 250]]], np.uint8)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 5, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, small)
    quad(gl, 100, 8, 40, 40)
    gl.glDisable(gl.GL_TEXTURE_2D)
