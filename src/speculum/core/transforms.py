"""4x4 homogeneous transforms (row-major NumPy arrays acting on column vectors: p' = M @ p).

Naming follows pbrt: ``eye_from_world`` maps world coordinates to eye coordinates.
Projection matrices are OpenGL's (glFrustum / glOrtho / gluPerspective): the eye looks
down -z, clip-space w = -z_eye for perspective, NDC depth in [-1, 1].
"""
import math

import numpy as np


def _vec3(v, name):
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"{name} must have 3 components, got shape {np.shape(v)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def identity():
    return np.eye(4)


def translate(x, y=None, z=None):
    """Translation by (x, y, z); ``translate((x, y, z))`` works too."""
    if y is None and z is None:
        x, y, z = _vec3(x, "translation")
    m = np.eye(4)
    m[:3, 3] = _vec3((x, y, z), "translation")
    return m


def scale(x, y=None, z=None):
    """Scale by (x, y, z); ``scale(s)`` scales uniformly."""
    if y is None and z is None:
        if np.ndim(x) == 0:
            x = y = z = float(x)
        else:
            x, y, z = _vec3(x, "scale")
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = _vec3((x, y, z), "scale")
    return m


def rotate(angle_deg, axis=(0.0, 0.0, 1.0)):
    """Rotation by ``angle_deg`` degrees about ``axis`` (right-handed), as glRotate."""
    a = _vec3(axis, "axis")
    n = np.linalg.norm(a)
    if n == 0:
        raise ValueError("rotation axis must be non-zero")
    x, y, z = a / n
    t = math.radians(float(angle_deg))
    c, s = math.cos(t), math.sin(t)
    C = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = [[x * x * C + c, x * y * C - z * s, x * z * C + y * s],
                 [y * x * C + z * s, y * y * C + c, y * z * C - x * s],
                 [x * z * C - y * s, y * z * C + x * s, z * z * C + c]]
    return m


def look_at(eye, target, up):
    """``eye_from_world`` for a camera at ``eye`` looking at ``target`` (gluLookAt)."""
    eye, target, up = _vec3(eye, "eye"), _vec3(target, "target"), _vec3(up, "up")
    f = target - eye
    if np.linalg.norm(f) == 0:
        raise ValueError("look_at: eye and target coincide")
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    if np.linalg.norm(s) < 1e-12:
        raise ValueError("look_at: up is parallel to the viewing direction")
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def frustum(left, right, bottom, top, near, far):
    """glFrustum."""
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    if n <= 0 or f <= 0 or n == f or l == r or b == t:
        raise ValueError(f"frustum: need 0 < near != far and non-empty extents "
                         f"(got l={l} r={r} b={b} t={t} n={n} f={f})")
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]], dtype=np.float64)


def perspective(fovy_deg, aspect, near, far):
    """gluPerspective."""
    if not 0 < fovy_deg < 180:
        raise ValueError(f"fovy must be in (0, 180) degrees, got {fovy_deg}")
    t = near * math.tan(math.radians(fovy_deg) / 2)
    return frustum(-t * aspect, t * aspect, -t, t, near, far)


def ortho(left, right, bottom, top, near, far):
    """glOrtho."""
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    if l == r or b == t or n == f:
        raise ValueError("ortho: extents must be non-empty")
    return np.array([[2 / (r - l), 0, 0, -(r + l) / (r - l)],
                     [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                     [0, 0, -2 / (f - n), -(f + n) / (f - n)],
                     [0, 0, 0, 1]], dtype=np.float64)


def normal_matrix(m):
    """Inverse transpose of the upper 3x3: normals transform by it (pbrt's Normal3f rule)."""
    return np.linalg.inv(np.asarray(m, dtype=np.float64)[:3, :3]).T


def transform_points(m, p):
    """p: (N, 3) -> (N, 3), affine part of ``m`` (no divide)."""
    m = np.asarray(m, dtype=np.float64)
    return p @ m[:3, :3].T + m[:3, 3]
