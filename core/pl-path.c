/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-path"
#include "config.h"

#include <math.h>

#include "pl-scene.h"

PlPath *
pl_path_new (const char *name, double fov, guint frames)
{
  PlPath *p = g_new0 (PlPath, 1);
  p->name = g_strdup (name ? name : "");
  p->fov = fov;
  p->frames = frames;
  return p;
}

void
pl_path_free (PlPath *p)
{
  if (p == NULL)
    return;
  g_free (p->name);
  PL_ARRAY_CLEAR (p->keys);
  g_free (p);
}

PlPath *
pl_path_copy (const PlPath *src)
{
  PlPath *p = pl_path_new (src->name, src->fov, src->frames);
  for (guint i = 0; i < src->keys.n; i++)
    PL_ARRAY_APPEND (p->keys, src->keys.v[i]);
  return p;
}

void
pl_path_add_key (PlPath *p, double t, PlVec3 eye, double yaw, double pitch)
{
  PlKeyFrame *k = PL_ARRAY_PUSH (p->keys);
  k->t = t;
  k->eye = eye;
  k->yaw = yaw;
  k->pitch = pitch;
}

/* Linear interpolation between the two key frames around the frame's time;
 * yaw turns the shorter way. Times are spread evenly from the first key to the last. */
void
pl_path_sample (const PlPath *p, guint frame, PlVec3 *eye, double *yaw, double *pitch)
{
  g_return_if_fail (p->keys.n > 0);
  const PlKeyFrame *k = p->keys.v;
  guint n = p->keys.n;
  if (n == 1 || p->frames <= 1)
    {
      *eye = k[0].eye; *yaw = k[0].yaw; *pitch = k[0].pitch;
      return;
    }
  frame = MIN (frame, p->frames - 1);
  double t = k[0].t + (k[n - 1].t - k[0].t) * frame / (double) (p->frames - 1);
  guint lo = 0, hi = n - 1;
  while (hi - lo > 1)
    {
      guint mid = (lo + hi) / 2;
      if (k[mid].t <= t)
        lo = mid;
      else
        hi = mid;
    }
  double span = k[hi].t - k[lo].t;
  double u = span > 0 ? CLAMP ((t - k[lo].t) / span, 0.0, 1.0) : 0.0;
  *eye = pl_vec3_add (k[lo].eye, pl_vec3_scale (pl_vec3_sub (k[hi].eye, k[lo].eye), u));
  double dyaw = remainder (k[hi].yaw - k[lo].yaw, 2 * G_PI);
  *yaw = k[lo].yaw + dyaw * u;
  *pitch = k[lo].pitch + (k[hi].pitch - k[lo].pitch) * u;
}
