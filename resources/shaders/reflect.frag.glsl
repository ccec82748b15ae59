#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Additive blending: the radial highlight brightens the floor under it.
in vec2 v_uv;
in vec3 v_tint;
uniform sampler2D u_reflection;
layout(location = 0) out vec4 o_color;

void main ()
{
  float h = texture (u_reflection, v_uv).r;
  o_color = vec4 (v_tint * h, 1.0);
}
