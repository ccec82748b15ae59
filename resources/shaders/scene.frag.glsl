#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// PL_LIGHTMAP: the wall shadow atlas (paper §3.1 illumination textures). Its
// texel is the share m of the lamps' light that the shades let through
// (core/render/pl-lightmap.c); the blocked part of this fragment's lamp light
// is taken off: one fetch, no transcendental. Everything no lamp shades
// samples the atlas's white corner.
in vec4 v_color;
#ifdef PL_LIGHTMAP
in vec2 v_lightmap;
in vec3 v_lamp;
uniform sampler2D u_lightmap;
#endif
layout(location = 0) out vec4 o_color;

void main ()
{
#ifdef PL_LIGHTMAP
  vec3 keep = texture (u_lightmap, v_lightmap).rgb;
  o_color = vec4 (v_color.rgb - v_lamp * (1.0 - keep), v_color.a);
#else
  o_color = v_color;
#endif
}
