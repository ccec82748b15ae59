#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Software vertex colours (paper §5): the CPU already lit every vertex; the
// GPU only transforms and interpolates the colour stream.

layout(location = 0) in vec3 a_position;
layout(location = 3) in vec4 a_lit;

uniform mat4 u_view_proj;

invariant gl_Position;
out vec4 v_color;

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
  v_color = a_lit;
}
