/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The generators' entry point and their private random number generator. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <string.h>

#include "pl-generate-private.h"

G_DEFINE_QUARK (pl-generate-error-quark, pl_generate_error)

/* ---- PRNG ------------------------------------------------------------- */

static guint64
splitmix64 (guint64 *x)
{
  guint64 z = (*x += G_GUINT64_CONSTANT (0x9e3779b97f4a7c15));
  z = (z ^ (z >> 30)) * G_GUINT64_CONSTANT (0xbf58476d1ce4e5b9);
  z = (z ^ (z >> 27)) * G_GUINT64_CONSTANT (0x94d049bb133111eb);
  return z ^ (z >> 31);
}

void
pl_rng_init (PlRng *r, guint64 seed)
{
  guint64 x = seed;
  for (guint i = 0; i < 4; i++)
    r->s[i] = splitmix64 (&x);
}

static inline guint64
rotl (guint64 x, int k)
{
  return (x << k) | (x >> (64 - k));
}

guint64
pl_rng_next (PlRng *r)
{
  guint64 *s = r->s;
  guint64 result = rotl (s[1] * 5, 7) * 9;
  guint64 t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl (s[3], 45);
  return result;
}

double
pl_rng_uniform (PlRng *r)
{
  return (double) (pl_rng_next (r) >> 11) * 0x1.0p-53;
}

guint
pl_rng_below (PlRng *r, guint n)
{
  g_return_val_if_fail (n > 0, 0);
  /* Reject the top partial block so every residue is equally likely. */
  guint64 limit = G_MAXUINT64 - G_MAXUINT64 % n;
  guint64 x;
  do
    x = pl_rng_next (r);
  while (x >= limit);
  return (guint) (x % n);
}

gboolean
pl_rng_chance (PlRng *r, double p)
{
  return pl_rng_uniform (r) < p;
}

/* ---- dispatch --------------------------------------------------------- */

PlScene *
pl_generate (const PlGenerateOptions *options, PlCatalog *catalog, GError **error)
{
  g_return_val_if_fail (options != NULL, NULL);
  const char *preset = options->preset ? options->preset : "department";
  if (strcmp (preset, "department") == 0)
    return _pl_generate_department (options, catalog, error);
  if (strcmp (preset, "grid") == 0)
    return _pl_generate_grid (options, catalog, error);
  g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_PRESET,
               "unknown preset “%s” (expected “department” or “grid”)", preset);
  return NULL;
}
