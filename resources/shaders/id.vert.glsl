#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// The pixel reference: positions only, the same transform as the scene.
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
invariant gl_Position;

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
}
