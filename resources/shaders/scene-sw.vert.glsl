#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Software vertex colours (paper §5): the CPU already lit every vertex; the
// GPU only transforms and interpolates the colour stream. PL_LIGHTMAP adds
// the atlas coordinates and the lamps' share of the colour, which the CPU
// computed with it (core/render/pl-lightmap.c).

layout(location = 0) in vec3 a_position;
layout(location = 3) in vec4 a_lit;
#ifdef PL_LIGHTMAP
layout(location = 6) in vec2 a_lightmap;
layout(location = 7) in vec4 a_lamp;
out vec2 v_lightmap;
out vec3 v_lamp;
#endif

uniform mat4 u_view_proj;

invariant gl_Position;
out vec4 v_color;

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
  v_color = a_lit;
#ifdef PL_LIGHTMAP
  v_lightmap = a_lightmap;
  v_lamp = a_lamp.rgb;
#endif
}
