#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Floor reflection map (paper §3.1): a floating quad slightly above the floor,
// placed each frame where the eye sees the mirror image of a light.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 a_color;
layout(location = 4) in vec2 a_uv;

uniform mat4 u_view_proj;
out vec2 v_uv;
out vec3 v_tint;

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
  v_uv = a_uv;
  v_tint = a_color.rgb;
}
