#!/usr/bin/python3
"""pyopengl_scene.py OUT.png - a PyOpenGL client (Debian's python3-opengl) on an OSMesa
context: a lit, textured sphere and a floor from vertex arrays (glVertexPointer, glNormalPointer,
glTexCoordPointer; glDrawElements and glDrawArrays), read back with glReadPixels into numpy and
written as a PNG. Needs PYOPENGL_PLATFORM=osmesa; PyOpenGL then dlopens libOSMesa.so, so the
library it gets is whichever LD_LIBRARY_PATH (softgl-run) or the system offers. Prints
GL_RENDERER, which tests/compat checks."""
import ctypes
import os
import struct
import sys
import zlib

import numpy as np

if os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
    sys.exit("pyopengl_scene.py: run with PYOPENGL_PLATFORM=osmesa")

from OpenGL import GL as gl  # noqa: E402 (the platform must be chosen first)
from OpenGL import arrays, osmesa  # noqa: E402

W, H = 160, 120


def write_png(path, rgba_bottom_up):
    """RGBA8 rows bottom-up (as glReadPixels gives them) to a PNG, top row first."""
    img = np.ascontiguousarray(rgba_bottom_up[::-1])
    raw = b"".join(b"\x00" + row.tobytes() for row in img)  # filter type 0 per row

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", img.shape[1], img.shape[0], 8, 6, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def sphere(n_lat, n_lon):
    """positions (= normals) and texture coordinates of a unit sphere, triangle indices"""
    lat = np.linspace(0, np.pi, n_lat + 1)
    lon = np.linspace(0, 2 * np.pi, n_lon + 1)
    th, ph = np.meshgrid(lat, lon, indexing="ij")
    pos = np.stack([np.sin(th) * np.cos(ph), np.cos(th), np.sin(th) * np.sin(ph)], -1)
    uv = np.stack([ph / (2 * np.pi) * 4, th / np.pi * 2], -1)
    idx = []
    for i in range(n_lat):
        for j in range(n_lon):
            a, b = i * (n_lon + 1) + j, (i + 1) * (n_lon + 1) + j
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return (pos.reshape(-1, 3).astype(np.float32), uv.reshape(-1, 2).astype(np.float32),
            np.array(idx, dtype=np.uint16))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: pyopengl_scene.py OUT.png")
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, gl.GL_UNSIGNED_BYTE, W, H):
        sys.exit("pyopengl_scene.py: no OSMesa context")
    print("GL_RENDERER=" + gl.glGetString(gl.GL_RENDERER).decode())

    gl.glClearColor(0.1, 0.1, 0.3, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-2.0, 4.0, 3.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.95, 0.9, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)

    # an 8x8 checker, red and yellow, modulated by the lighting
    checker = np.zeros((8, 8, 3), np.uint8)
    on = (np.add.outer(np.arange(8), np.arange(8)) % 2).astype(bool)
    checker[on] = (230, 40, 30)
    checker[~on] = (250, 220, 90)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, checker)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)

    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)

    # the sphere, indexed
    pos, uv, idx = sphere(16, 24)
    gl.glPushMatrix()
    gl.glTranslatef(0.5, 0.2, -5)
    gl.glRotatef(30, 1, 0, 0)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, pos)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_SHORT, idx)
    gl.glPopMatrix()

    # the floor, two triangles from glDrawArrays, interleaved in one array (stride 32 bytes)
    floor = np.array([
        # x, y, z, nx, ny, nz, s, t
        [-3, -1.2, -3, 0, 1, 0, 0, 0], [3, -1.2, -3, 0, 1, 0, 3, 0], [3, -1.2, -8, 0, 1, 0, 3, 3],
        [-3, -1.2, -3, 0, 1, 0, 0, 0], [3, -1.2, -8, 0, 1, 0, 3, 3], [-3, -1.2, -8, 0, 1, 0, 0, 3],
    ], np.float32)
    # (a numpy slice such as floor[:, 3:] would be copied by PyOpenGL into a packed array, so
    # the normal and texture coordinate pointers are raw addresses into the one array)
    stride, base = floor.strides[0], floor.ctypes.data
    gl.glVertexPointer(3, gl.GL_FLOAT, stride, ctypes.c_void_p(base))
    gl.glNormalPointer(gl.GL_FLOAT, stride, ctypes.c_void_p(base + 12))
    gl.glTexCoordPointer(2, gl.GL_FLOAT, stride, ctypes.c_void_p(base + 24))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    gl.glFinish()

    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    pixels = gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    img = np.frombuffer(pixels, np.uint8).reshape(H, W, 4)
    err = gl.glGetError()
    if err != gl.GL_NO_ERROR:
        sys.exit("pyopengl_scene.py: GL error 0x%x" % err)
    write_png(sys.argv[1], img)
    osmesa.OSMesaDestroyContext(ctx)


main()
