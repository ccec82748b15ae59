#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Soft-shadow decals (paper §3.1): copies of wall triangles with light-space
// coordinates s = u / d, t = (z_light - z) / d (u along the wall from the foot
// of the light's perpendicular, d the light's distance to the wall plane).
// Both are linear on the plane, so they interpolate exactly. a_loss is the
// lamp's own diffuse contribution at the vertex (what its shade can block).
layout(location = 0) in vec3 a_position;
layout(location = 4) in vec2 a_st;
layout(location = 5) in vec3 a_loss;

uniform mat4 u_view_proj;
invariant gl_Position;
out vec2 v_st;
out vec3 v_loss;

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
  v_st = a_st;
  v_loss = a_loss;
}
