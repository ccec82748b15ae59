#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// The shared shadow map is stored over (atan s, atan t) so one texture covers
// the whole wall for any light distance; its lit region is bounded by the
// hyperbola t² tan²θ - s² = 1 where the lamp's cone meets the wall.
// Reverse-subtract blending: the blocked part of this lamp's light is taken
// off the framebuffer colour.
in vec2 v_st;
in vec3 v_loss;
uniform sampler2D u_shadow;
layout(location = 0) out vec4 o_color;

const float INV_PI = 0.31830988618;

void main ()
{
  vec2 uv = atan (v_st) * INV_PI + 0.5;
  float lit = texture (u_shadow, uv).r;
  o_color = vec4 (v_loss * (1.0 - lit), 0.0);
}
