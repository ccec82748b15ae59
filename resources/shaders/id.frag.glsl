#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// One draw of the whole index buffer: gl_PrimitiveID is the triangle's index
// in the model (its polygon id); 0 is left for the background.
uniform uint u_base;
layout(location = 0) out uint o_id;

void main ()
{
  o_id = uint (gl_PrimitiveID) + u_base + 1u;
}
