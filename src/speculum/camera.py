"""Cameras: where the eye is (view matrix) and how it projects (projection matrix).

The eye looks down -z of its own frame, x right, y up (OpenGL, trimesh).  Every camera
is an ``eye_from_world`` matrix plus a rule that builds the projection for an image size:

* ``Camera.look_at(eye, target, up, fovy)``: perspective, vertical field of view in
  degrees, aspect from the image;
* ``Camera.frustum(left, right, bottom, top, near, far, ...)``: glFrustum's off-axis one;
* ``Camera.orthographic(height, ...)`` or ``Camera.ortho(l, r, b, t, ...)``: parallel;
* ``Camera.from_intrinsics(fx, fy, cx, cy, ...)``: a pinhole in pixel units, with image
  coordinates x right and y *down* from the top-left corner, where the centre of pixel
  (i, j) is (i + 0.5, j + 0.5) (so cx = width / 2 is the image centre).

``near`` and ``far`` may be left out: they are then fitted to the scene's bounding
sphere at render time (near never below 1/10000 of far, to keep depth precision).
"""

import numpy as np

from .core import transforms as T


class Camera:
    def __init__(self, eye_from_world=None, kind="perspective", fovy=45.0, window=None,
                 intrinsics=None, ortho_height=None, near=None, far=None):
        self.eye_from_world = np.eye(4) if eye_from_world is None else np.asarray(eye_from_world, dtype=np.float64)
        if self.eye_from_world.shape != (4, 4) or not np.all(np.isfinite(self.eye_from_world)):
            raise ValueError("eye_from_world must be a finite 4x4 matrix")
        self.kind = kind
        self.fovy = float(fovy)
        self.window = window               # (l, r, b, t) at the near plane (frustum) or view (ortho)
        self.intrinsics = intrinsics       # (fx, fy, cx, cy)
        self.ortho_height = ortho_height
        for name, v in (("near", near), ("far", far)):
            if v is not None and not (np.isfinite(v) and (v > 0 or kind == "orthographic")):
                raise ValueError(f"{name} must be a finite positive number, got {v}")
        if near is not None and far is not None and not near < far:
            raise ValueError(f"near ({near}) must be less than far ({far})")
        self.near = None if near is None else float(near)
        self.far = None if far is None else float(far)

    # ------------------------------------------------------------------ constructors
    @classmethod
    def look_at(cls, eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), fovy=45.0,
                near=None, far=None):
        if not 0 < fovy < 180:
            raise ValueError(f"fovy must be in (0, 180) degrees, got {fovy}")
        return cls(T.look_at(eye, target, up), "perspective", fovy=fovy, near=near, far=far)

    @classmethod
    def frustum(cls, left, right, bottom, top, near, far, eye_from_world=None):
        T.frustum(left, right, bottom, top, near, far)   # validates
        return cls(eye_from_world, "frustum", window=(left, right, bottom, top), near=near, far=far)

    @classmethod
    def ortho(cls, left, right, bottom, top, near, far, eye_from_world=None):
        T.ortho(left, right, bottom, top, near, far)
        return cls(eye_from_world, "orthographic", window=(left, right, bottom, top),
                   near=near, far=far)

    @classmethod
    def orthographic(cls, height=2.0, eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0),
                     up=(0.0, 1.0, 0.0), near=None, far=None):
        """Parallel projection showing ``height`` world units vertically (aspect from the image)."""
        if not height > 0:
            raise ValueError(f"height must be > 0, got {height}")
        return cls(T.look_at(eye, target, up), "orthographic", ortho_height=float(height),
                   near=near, far=far)

    @classmethod
    def from_intrinsics(cls, fx, fy, cx, cy, eye_from_world=None, world_from_eye=None,
                        near=None, far=None):
        """Pinhole camera: pixel u = cx + fx * x_e / (-z_e), v = cy - fy * y_e / (-z_e)
        (v down from the top row).  Pose: ``eye_from_world`` or its inverse
        ``world_from_eye`` (trimesh's / pyrender's camera pose, looking down -z)."""
        if not (fx > 0 and fy > 0 and np.isfinite(cx) and np.isfinite(cy)):
            raise ValueError("fx, fy must be > 0 and cx, cy finite")
        if world_from_eye is not None:
            eye_from_world = np.linalg.inv(np.asarray(world_from_eye, dtype=np.float64))
        return cls(eye_from_world, "intrinsics", intrinsics=(float(fx), float(fy), float(cx), float(cy)),
                   near=near, far=far)

    # ------------------------------------------------------------------ matrices
    @property
    def world_from_eye(self):
        return np.linalg.inv(self.eye_from_world)

    @property
    def position(self):
        """Eye position in world space."""
        return self.world_from_eye[:3, 3].copy()

    def clip_range(self, bounds_center=None, bounds_radius=None):
        """(near, far): the given ones, or fitted to a bounding sphere in world space."""
        near, far = self.near, self.far
        if near is not None and far is not None:
            return near, far
        if bounds_center is None or bounds_radius is None or bounds_radius <= 0:
            c_eye, r = np.zeros(3), 1.0
            d = 5.0
        else:
            c_eye = T.transform_points(self.eye_from_world, np.asarray(bounds_center)[None])[0]
            r = float(bounds_radius)
            d = -c_eye[2]
        if self.kind == "orthographic":
            nf = (d - 1.01 * r, d + 1.01 * r)
        else:
            f_fit = max(d + 1.01 * r, 1e-3)
            nf = (max(d - 1.01 * r, f_fit * 1e-4), f_fit)
        near = nf[0] if near is None else near
        far = nf[1] if far is None else far
        if not far > near:
            far = near + max(1.0, abs(near))
        return near, far

    def projection(self, width, height, near, far):
        """Clip_from_eye (4x4) for an image of width x height pixels."""
        aspect = width / height
        if self.kind == "perspective":
            return T.perspective(self.fovy, aspect, near, far)
        if self.kind == "frustum":
            return T.frustum(*self.window, near, far)
        if self.kind == "orthographic":
            if self.window is not None:
                return T.ortho(*self.window, near, far)
            h = self.ortho_height / 2
            return T.ortho(-h * aspect, h * aspect, -h, h, near, far)
        fx, fy, cx, cy = self.intrinsics
        # pixel centre (i + 0.5) maps to NDC 2 (i + 0.5) / width - 1; principal point cx
        # (pixels from the left) to NDC x0 = 2 cx / width - 1, and v down -> y up
        x0 = 2.0 * cx / width - 1.0
        y0 = 1.0 - 2.0 * cy / height
        P = np.zeros((4, 4))
        P[0, 0] = 2.0 * fx / width
        P[0, 2] = -x0
        P[1, 1] = 2.0 * fy / height
        P[1, 2] = -y0
        P[2, 2] = -(far + near) / (far - near)
        P[2, 3] = -2.0 * far * near / (far - near)
        P[3, 2] = -1.0
        return P

    def __repr__(self):
        return f"Camera({self.kind}, position={np.round(self.position, 4).tolist()})"
