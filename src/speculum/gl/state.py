"""The OpenGL context: every piece of GL 1.x state with the spec's defaults, written once.

This is the only stateful part of speculum.  Entry points (``api.py``) validate and record
errors, then change this state; derived state (packed light rows, materials) is rebuilt
at draw time by ``draw.py``.  Framebuffer rows are bottom first, as GL's window y.
"""
import math

import numpy as np

from . import constants as C
from ..lighting.material import (M_ALPHA, M_AMBIENT, M_DIFFUSE, M_EMISSION, M_SHININESS,
                                 M_SPECULAR, MATERIAL_SIZE)

MAX_LIGHTS = 8
MAX_MODELVIEW_STACK_DEPTH = 32     # Mesa's limits
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
MAX_CLIP_PLANES = 8
MAX_TEXTURE_SIZE = 16384
MAX_LIST_NESTING = 64


class LightState:
    """One GL_LIGHTi.  position and spot_direction are stored in eye space (transformed by
    the modelview current at the glLight call, as the spec says)."""

    def __init__(self, index):
        white = index == 0
        self.ambient = np.array([0.0, 0.0, 0.0, 1.0])
        self.diffuse = np.array([1.0, 1.0, 1.0, 1.0]) if white else np.array([0.0, 0.0, 0.0, 1.0])
        self.specular = self.diffuse.copy()
        self.position = np.array([0.0, 0.0, 1.0, 0.0])
        self.spot_direction = np.array([0.0, 0.0, -1.0])
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.attenuation = np.array([1.0, 0.0, 0.0])   # constant, linear, quadratic

    def copy(self):
        other = LightState.__new__(LightState)
        other.__dict__ = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        return other


# the fields of MaterialState in its row (``MaterialState.row``): (first entry, entries;
# 0 for a scalar); the diffuse colour's alpha is the entry after its rgb (M_ALPHA)
_ROW_SPANS = {"emission": (M_EMISSION, 3), "ambient": (M_AMBIENT, 3), "diffuse": (M_DIFFUSE, 4),
              "specular": (M_SPECULAR, 3), "shininess": (M_SHININESS, 0)}
assert M_ALPHA == M_DIFFUSE + 3


class MaterialState:
    def __init__(self):
        self.ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.diffuse = np.array([0.8, 0.8, 0.8, 1.0])
        self.specular = np.array([0.0, 0.0, 0.0, 1.0])
        self.emission = np.array([0.0, 0.0, 0.0, 1.0])
        self.shininess = 0.0
        self.color_indexes = np.array([0.0, 1.0, 1.0])

    def copy(self):
        other = MaterialState.__new__(MaterialState)
        other.__dict__.update({k: (v.copy() if isinstance(v, np.ndarray) else v)
                               for k, v in self.__dict__.items()})
        return other

    def __setattr__(self, name, value):
        # a field set brings the cached row of the pipeline's material table
        # (``row``) up to date: patched, not dropped, since glMaterial gives a queued
        # object's states new values on copies that share the row (``shallow_copy``),
        # and rebuilding the rows of a hundred such states cost a millisecond a frame
        d = self.__dict__
        d[name] = value
        span = _ROW_SPANS.get(name)
        # (taken off first: a value that fails to convert leaves no stale row; the other
        # fields are not in the row and leave it)
        row = d.pop("_row", None) if span is not None else None
        if row is not None:
            at, k = span
            if k == 0:
                vals = (float(value),)
            else:
                vals = tuple((value.tolist() if isinstance(value, np.ndarray)
                              else [float(x) for x in value])[:k])
            d["_row"] = row[:at] + vals + row[at + len(vals):]

    def row(self):
        """The material table's row (MATERIAL_SIZE,) of this state, as a tuple, its
        texture index 0 (the draw sets it); kept until a field of it is set, which
        patches it (``__setattr__``): a queue of objects has a state per object, most
        of them drawn again next frame."""
        row = self.__dict__.get("_row")
        if row is None:
            r = [0.0] * MATERIAL_SIZE
            r[M_EMISSION:M_EMISSION + 3] = np.asarray(self.emission, np.float64)[:3].tolist()
            r[M_AMBIENT:M_AMBIENT + 3] = np.asarray(self.ambient, np.float64)[:3].tolist()
            r[M_DIFFUSE:M_DIFFUSE + 3] = np.asarray(self.diffuse, np.float64)[:3].tolist()
            r[M_ALPHA] = float(self.diffuse[3])
            r[M_SPECULAR:M_SPECULAR + 3] = np.asarray(self.specular, np.float64)[:3].tolist()
            r[M_SHININESS] = float(self.shininess)
            row = self.__dict__["_row"] = tuple(r)
        return row

    def shallow_copy(self):
        """A new state with the same values, sharing their arrays: for copy on write
        (glMaterial and colour-material tracking assign new arrays to the fields, and
        nothing writes into them)."""
        other = MaterialState.__new__(MaterialState)
        other.__dict__.update(self.__dict__)
        return other


class TextureObject:
    """A texture name's state: levels uploaded by glTexImage2D and its parameters."""

    def __init__(self, name):
        self.name = name
        self.target = None
        self.levels = {}          # level -> (h, w, components) float32, row 0 at t = 0
        self.internal_format = {} # level -> GL internal format
        self.min_filter = C.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = C.GL_LINEAR
        self.wrap_s = C.GL_REPEAT
        self.wrap_t = C.GL_REPEAT
        self.border_color = np.zeros(4)
        self.generate_mipmap = False
        self.version = 0          # bumped on every change: the packed Texture is cached on it
        self._cache = None


# Capabilities glEnable/glDisable accept, with their defaults (all off but dither and
# multisample, as the spec says).
CAPABILITIES = {
    C.GL_ALPHA_TEST: False, C.GL_AUTO_NORMAL: False, C.GL_BLEND: False, C.GL_COLOR_LOGIC_OP: False,
    C.GL_COLOR_MATERIAL: False, C.GL_COLOR_SUM: False, C.GL_CULL_FACE: False,
    C.GL_DEPTH_TEST: False, C.GL_DITHER: True, C.GL_FOG: False, C.GL_LIGHTING: False,
    C.GL_LINE_SMOOTH: False, C.GL_LINE_STIPPLE: False, C.GL_MULTISAMPLE: True,
    C.GL_NORMALIZE: False, C.GL_POINT_SMOOTH: False, C.GL_POLYGON_OFFSET_FILL: False,
    C.GL_POLYGON_OFFSET_LINE: False, C.GL_POLYGON_OFFSET_POINT: False,
    C.GL_POLYGON_SMOOTH: False, C.GL_POLYGON_STIPPLE: False, C.GL_RESCALE_NORMAL: False,
    C.GL_SCISSOR_TEST: False, C.GL_STENCIL_TEST: False, C.GL_TEXTURE_1D: False,
    C.GL_TEXTURE_2D: False, C.GL_TEXTURE_GEN_S: False, C.GL_TEXTURE_GEN_T: False,
    C.GL_TEXTURE_GEN_R: False, C.GL_TEXTURE_GEN_Q: False, C.GL_SAMPLE_ALPHA_TO_COVERAGE: False,
    C.GL_SAMPLE_COVERAGE: False, C.GL_INDEX_LOGIC_OP: False, C.GL_MAP1_VERTEX_3: False,
    C.GL_MAP2_VERTEX_3: False, C.GL_POINT_SPRITE: False, C.GL_VERTEX_PROGRAM_POINT_SIZE: False,
}
for _i in range(MAX_LIGHTS):
    CAPABILITIES[C.GL_LIGHT0 + _i] = False
for _i in range(MAX_CLIP_PLANES):
    CAPABILITIES[C.GL_CLIP_PLANE0 + _i] = False

CLIENT_ARRAYS = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY, C.GL_TEXTURE_COORD_ARRAY,
                 C.GL_SECONDARY_COLOR_ARRAY, C.GL_INDEX_ARRAY, C.GL_EDGE_FLAG_ARRAY,
                 C.GL_FOG_COORD_ARRAY)


class Context:
    """An offscreen RGBA8 context with a 24-bit depth and an 8-bit stencil buffer."""

    def __init__(self, width, height):
        from ..raster.pipeline import check_size
        check_size(width, height)
        self.width, self.height = int(width), int(height)
        self.color = np.zeros((self.height, self.width, 4), np.uint8)
        self.depth = np.ones((self.height, self.width), np.float32)
        self.stencil = np.zeros((self.height, self.width), np.uint8)
        self.error = C.GL_NO_ERROR
        self.raise_errors = True
        self.reset_state()

    # A glClear of a whole buffer is kept pending (``clear_word``, the pixel word the
    # colour buffer is cleared to, and ``clear_z``, the depth; -1 when none) until the
    # next opaque draw writes the cleared values tile by tile as it draws
    # (``fragment_ops.raster_gl_opaque``), or until anything else reads or writes the
    # buffer: ``color`` and ``depth`` fill it first, so every other reader sees the
    # cleared buffer.
    @property
    def color(self):
        """(H, W, 4) uint8, rows bottom first."""
        if self.clear_word >= 0:
            from ..raster.fragment_ops import fill_rows
            fill_rows(self._color.view(np.uint32)[:, :, 0], np.uint32(self.clear_word))
            self.clear_word = -1
        return self._color

    @color.setter
    def color(self, value):
        self._color = value
        self.clear_word = -1

    @property
    def depth(self):
        """(H, W) float32, rows bottom first."""
        if self.clear_z >= 0.0:
            from ..raster.fragment_ops import fill_rows
            fill_rows(self._depth, np.float32(self.clear_z))
            self.clear_z = -1.0
        return self._depth

    @depth.setter
    def depth(self, value):
        self._depth = value
        self.clear_z = -1.0

    def reset_state(self):
        self.enabled = dict(CAPABILITIES)
        self.client_enabled = {a: False for a in CLIENT_ARRAYS}
        self.pointers = {}              # array -> (size, type, stride, data ndarray)
        # transform
        self.matrix_mode = C.GL_MODELVIEW
        self.stacks = {C.GL_MODELVIEW: [np.eye(4)], C.GL_PROJECTION: [np.eye(4)],
                       C.GL_TEXTURE: [np.eye(4)], C.GL_COLOR: [np.eye(4)]}
        self.viewport = [0, 0, self.width, self.height]
        self.depth_range = [0.0, 1.0]
        self.scissor = [0, 0, self.width, self.height]
        self.clip_planes = [np.zeros(4) for _ in range(MAX_CLIP_PLANES)]   # eye space
        # current vertex attributes
        # current attributes are tuples of floats: immediate mode appends them per vertex
        self.current_color = (1.0, 1.0, 1.0, 1.0)
        self.current_secondary = (0.0, 0.0, 0.0, 1.0)
        self.current_normal = (0.0, 0.0, 1.0)
        self.current_texcoord = (0.0, 0.0, 0.0, 1.0)
        self.current_edge_flag = True
        # lighting
        self.lights = [LightState(i) for i in range(MAX_LIGHTS)]
        self.front = MaterialState()
        self.back = MaterialState()
        self.light_model_ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.light_model_local_viewer = False
        self.light_model_two_side = False
        self.light_model_color_control = C.GL_SINGLE_COLOR
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_mode = C.GL_AMBIENT_AND_DIFFUSE
        self.shade_model = C.GL_SMOOTH
        # fog
        self.fog_mode = C.GL_EXP
        self.fog_density = 1.0
        self.fog_start = 0.0
        self.fog_end = 1.0
        self.fog_color = np.zeros(4)
        self.fog_index = 0.0
        self.fog_coord_src = C.GL_FRAGMENT_DEPTH
        # rasterization
        self.point_size = 1.0
        self.line_width = 1.0
        self.line_stipple = (1, 0xFFFF)
        self.cull_face = C.GL_BACK
        self.front_face = C.GL_CCW
        self.polygon_mode = [C.GL_FILL, C.GL_FILL]   # front, back
        self.polygon_offset = (0.0, 0.0)
        # per-fragment operations
        self.depth_func = C.GL_LESS
        self.depth_mask = True
        self.color_mask = [True, True, True, True]
        self.blend_src_rgb = self.blend_src_alpha = C.GL_ONE
        self.blend_dst_rgb = self.blend_dst_alpha = C.GL_ZERO
        self.blend_equation = C.GL_FUNC_ADD
        self.blend_color = np.zeros(4)
        self.alpha_func = C.GL_ALWAYS
        self.alpha_ref = 0.0
        self.stencil_func = (C.GL_ALWAYS, 0, 0xFF)
        self.stencil_op = (C.GL_KEEP, C.GL_KEEP, C.GL_KEEP)
        self.stencil_mask = 0xFF
        self.logic_op = C.GL_COPY
        self.clear_color = np.zeros(4)
        self.clear_depth = 1.0
        self.clear_stencil = 0
        self.hints = {}
        # textures
        self.textures = {0: TextureObject(0)}
        self.texture_binding = {C.GL_TEXTURE_2D: 0, C.GL_TEXTURE_1D: 0}
        self.tex_env_mode = C.GL_MODULATE
        self.tex_env_color = np.zeros(4)
        self.unpack_alignment = 4
        self.pack_alignment = 4
        self.unpack_row_length = 0
        # display lists
        self.lists = {}
        self.list_base = 0
        self.compiling = None            # (name, mode, [recorded calls]) while inside glNewList
        self.list_depth = 0
        # glBegin/glEnd
        self.begin_mode = None
        self.batch = None                # immediate.Batch: primitives queued for one draw
        self.queued = []                 # immediate.Chunk: array draws queued before it
        self.queued_vertices = 0         # their vertices
        self.primitive = None            # the batch, between glBegin and glEnd
        self.recording = None            # the same while the fast entry points may fill it
        # attribute stacks
        self.attrib_stack = []
        self.client_attrib_stack = []
        self.render_mode = C.GL_RENDER

    @property
    def matrix(self):
        return self.stacks[self.matrix_mode][-1]

    @matrix.setter
    def matrix(self, m):
        self.stacks[self.matrix_mode][-1] = np.asarray(m, dtype=np.float64)

    @property
    def modelview(self):
        return self.stacks[C.GL_MODELVIEW][-1]

    @property
    def projection(self):
        return self.stacks[C.GL_PROJECTION][-1]

    def image_rgba(self):
        """(H, W, 4) uint8, top row first."""
        return self.color[::-1].copy()


def cos_cutoff(cutoff):
    return -2.0 if cutoff == 180.0 else math.cos(math.radians(cutoff))
