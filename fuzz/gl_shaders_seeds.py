#!/usr/bin/env python3
"""Writes the seed inputs of fuzz_gl_shaders (fuzz/corpus/gl_shaders/*.bin): op sequences spelled
in the byte format gl_shaders_fuzzer.cpp reads (config byte, width, height, then per op a category
byte, an op byte and the op's argument bytes), so that the fuzzer starts from programs that link,
draw with buffers, tessellate, render to a texture and blit. Run it after changing the format:
    python3 fuzz/gl_shaders_seeds.py
"""
import os
import re

here = os.path.dirname(os.path.abspath(__file__))
src = open(os.path.join(here, 'gl_shaders_fuzzer.cpp')).read()
body = src[src.index('constexpr GLenum kEnums[] = {'):]
body = body[:body.index('};')]
body = re.sub(r'//[^\n]*', '', body)
names = re.findall(r'GL_[A-Z0-9_]+', body)
N = len(names)
def enum(name):
    i = names.index(name)
    for k in range(0, 300):
        v = i + k * N
        if v < 65536 and (v & 0xff) < 224:
            return [v & 0xff, v >> 8]
    raise Exception(name)
def small(v):   # anyInt of -4..27
    return [(v + 4) << 3]
def byteint(v):  # anyInt of 0..255
    return [4, v]
def u16(v): return [v & 0xff, v >> 8]
def shader_recipe(r): return [0, 0, r, 1, 1, 0]
def gen_buffer(target='GL_ARRAY_BUFFER', slot=1): return [1, 0] + enum(target) + [slot]
def buffer_data(size, target='GL_ARRAY_BUFFER'): return [1, 2] + enum(target) + [0] + u16(size) + [17] + enum('GL_STATIC_DRAW')
def attrib_pointer(index, size, stride, integer=False):
    return [2, 3 if integer else 2, 1, index, size] + enum('GL_INT' if integer else 'GL_FLOAT') + [1, stride, 0] + ([] if integer else [0])
def enable_attrib(index): return [2, 4, 1, index]
def uniform_int(loc, v): return [0, 4, 1, loc + 1, 2, 0, 0, 0, 12] + v
def uniform_float(loc, f): return [0, 4, 1, loc + 1, 2, 0, 0, 0, 13, 2, int(f * 32 + 128)]
def uniform_vec4s(loc, count, offset): return [0, 4, 1, loc + 1, count + 1, offset, 0, 0, 3]
def draw_arrays(mode, count, first=0): return [3, 0, 1, mode, *u16(count), 1, 1, 4, 0, 1, 0, *u16(first)]
def draw_instanced(mode, count, instances): return [3, 2, 1, mode, *u16(count), 1, instances, 4, 0, 1, 0, *u16(0)]
def patch_vertices(n): return [0, 2, 0, 5] + enum('GL_PATCH_VERTICES') + byteint(n)
def gen_texture(target='GL_TEXTURE_2D', slot=2): return [4, 0] + enum(target) + [slot]
def tex_image(internal, w, h, fmt, typ, target='GL_TEXTURE_2D'):
    return [4, 1] + enum(target) + [1, 0] + enum(internal) + [w, h] + enum(fmt) + enum(typ) + [1]
def tex_param(pname, value, target='GL_TEXTURE_2D'): return [4, 4] + enum(target) + [1] + enum(pname) + [1] + enum(value)
def mipmap(target='GL_TEXTURE_2D'): return [4, 5] + enum(target) + enum(target)
def gen_framebuffer(slot=3): return [5, 0] + enum('GL_FRAMEBUFFER') + [1, slot]
def fb_texture(texslot=2): return [5, 2] + enum('GL_FRAMEBUFFER') + [1] + enum('GL_COLOR_ATTACHMENT0') + enum('GL_TEXTURE_2D') + [texslot, 1, 0, 1]
def bind_default_fb(): return [5, 1] + enum('GL_FRAMEBUFFER') + [1, 220]
def clear(): return [6, 6, 2] + enum('GL_COLOR_BUFFER_BIT')
def blit():
    coords = []
    for v in [0, 0, 32, 32, 40, 36, -4, 2]:
        coords += [1, (v + 4) % 72]
    return [5, 5] + enum('GL_FRAMEBUFFER') + [1] + coords + [2] + enum('GL_COLOR_BUFFER_BIT') + enum('GL_LINEAR')
def seed(config, w, h, ops):
    out = bytes([config, w, h])
    for op in ops: out += bytes(op)
    return out

seeds = {
  # core 3.3: integer uniforms with zero divisors and big shifts on a buffer-backed triangle list
  'core33_int_uniforms': seed(0x16, 32, 32, [shader_recipe(2), gen_buffer(), buffer_data(2048),
      attrib_pointer(0, 4, 16), enable_attrib(0)] + [uniform_int(l, small(v)) for l, v in [(0, 0), (1, 27), (2, -1), (3, 5)]]
      + [uniform_vec4s(0, 2, 250), draw_arrays(4, 96), draw_arrays(6, 40, 7)]),
  # core 3.3: the uniform-block / integer-attribute / sampler program, instanced
  'core33_blocks_instanced': seed(0x16, 48, 40, [shader_recipe(1), gen_buffer(), buffer_data(4096),
      attrib_pointer(0, 4, 32), enable_attrib(0), attrib_pointer(1, 2, 32, True), enable_attrib(1),
      attrib_pointer(2, 3, 32), enable_attrib(2), gen_buffer('GL_UNIFORM_BUFFER', 4), buffer_data(512, 'GL_UNIFORM_BUFFER'),
      [1, 7] + enum('GL_UNIFORM_BUFFER') + [1] + byteint(0) + [4],
      gen_texture('GL_TEXTURE_2D', 2), tex_image('GL_RGBA8UI', 16, 16, 'GL_RGBA_INTEGER', 'GL_UNSIGNED_BYTE'),
      uniform_int(0, small(3)), draw_instanced(4, 60, 3), draw_arrays(5, 30)]),
  # core 4.5: tessellation with a uniform level, then tessellation + geometry
  'core45_tessellation': seed(0x1e, 40, 40, [shader_recipe(5), gen_buffer(), buffer_data(1024),
      attrib_pointer(0, 4, 16), enable_attrib(0), patch_vertices(3), uniform_float(0, 3.5), uniform_float(1, 2.0),
      draw_arrays(14, 9), shader_recipe(6), patch_vertices(3), uniform_float(0, -2.0), uniform_int(1, small(9)),
      draw_arrays(14, 6)]),
  # compatibility: client arrays, a texture with mipmaps, render to texture, blit, the loop shader
  'compat_rtt_blit': seed(0x06, 32, 32, [shader_recipe(0), [2, 2, 1, 0, 4] + enum('GL_FLOAT') + [1, 16, 0, 0], enable_attrib(0),
      gen_texture(), tex_image('GL_RGBA8', 32, 32, 'GL_RGBA', 'GL_UNSIGNED_BYTE'), tex_param('GL_TEXTURE_MIN_FILTER', 'GL_LINEAR_MIPMAP_LINEAR'),
      mipmap(), gen_framebuffer(), fb_texture(), clear(), draw_arrays(4, 30), bind_default_fb(), blit(),
      shader_recipe(3), uniform_int(0, byteint(200)), draw_arrays(1, 20)]),
}
for name, data in seeds.items():
    open(os.path.join(here, 'corpus', 'gl_shaders', name + '.bin'), 'wb').write(data)
    print(name, len(data))
