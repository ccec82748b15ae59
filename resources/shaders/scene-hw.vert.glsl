#version 330 core
// SPDX-License-Identifier: GPL-3.0-or-later
// Shader lighting (paper §5, the "hardware" path): per-vertex (Gouraud)
// diffuse + Blinn-Phong specular from at most 8 lights, headlight included,
// as fixed-function OpenGL computed it. The diffuse term is the same formula
// as the CPU path in pl-lighting-sw.c, so the two agree when specular is 0.
// PL_LIGHTMAP (defined by the renderer when a wall shadow atlas exists) adds
// the atlas coordinates and the lamps' share of the colour, v_lamp, which the
// fragment shader scales by the shade (core/render/pl-lightmap.c).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
#ifdef PL_LIGHTMAP
layout(location = 6) in vec2 a_lightmap;
out vec2 v_lightmap;
out vec3 v_lamp;
#endif

uniform mat4  u_view_proj;
uniform vec3  u_eye;
uniform float u_ambient;
uniform float u_headlight;
uniform float u_specular;
uniform float u_range;
uniform int   u_n_lights;
uniform vec3  u_light_pos[8];
uniform vec3  u_light_color[8];
uniform vec2  u_light_z[8];

invariant gl_Position;
out vec4 v_color;

const float D0 = 2.5;   // PL_LIGHT_D0

float attenuation (float d)
{
  if (d >= u_range)
    return 0.0;
  float q = d / u_range;
  float w = (1.0 - q * q);
  return w * w / (1.0 + (d / D0) * (d / D0));
}

void main ()
{
  gl_Position = u_view_proj * vec4 (a_position, 1.0);
  vec3 n = a_normal;
  vec3 to_eye = u_eye - a_position;
  float de = length (to_eye);
  vec3 ve = de > 0.0 ? to_eye / de : vec3 (0.0);
  vec3 lamps = vec3 (0.0);
  vec3 spec = vec3 (0.0);
  for (int i = 0; i < u_n_lights; i++)
    {
      if (a_position.z < u_light_z[i].x || a_position.z > u_light_z[i].y)
        continue;
      vec3 l = u_light_pos[i] - a_position;
      float d = length (l);
      if (d <= 0.0)
        continue;
      l /= d;
      float ndl = dot (n, l);
      if (ndl <= 0.0)
        continue;
      float att = attenuation (d);
      lamps += u_light_color[i] * (ndl * att);
      float ndh = max (dot (n, normalize (l + ve)), 0.0);
      spec += u_light_color[i] * (u_specular * att * pow (ndh, 32.0));
    }
  vec3 unlit = a_color.rgb * (u_ambient + u_headlight * max (dot (n, ve), 0.0));
  v_color = vec4 (clamp (unlit + a_color.rgb * lamps + spec, 0.0, 1.0), 1.0);
#ifdef PL_LIGHTMAP
  // The lamps' share of the displayed (clamped) colour: a shade can take off
  // no more, so a wall never falls below its ambient and headlight colour.
  v_lightmap = a_lightmap;
  v_lamp = min (a_color.rgb * lamps, v_color.rgb - min (unlit, v_color.rgb));
#endif
}
