/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-array.h: typed growable arrays, `PL_ARRAY (T) name;` gives name.v, name.n, name.cap. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

#define PL_ARRAY(T) struct { T *v; guint n; guint cap; }

/* Ensures *v has room for at least `need` elements of `elt` bytes; returns the (maybe moved) block. */
static inline void *
pl_array_reserve (void *v, guint *cap, guint need, gsize elt)
{
  if (need <= *cap)
    return v;
  guint c = MAX (*cap * 2, 8u);
  while (c < need)
    c *= 2;
  *cap = c;
  return g_realloc_n (v, c, elt);
}

/* Appends one zeroed element and returns a pointer to it. */
#define PL_ARRAY_PUSH(a) \
  ((a).v = pl_array_reserve ((a).v, &(a).cap, (a).n + 1, sizeof *(a).v), \
   memset (&(a).v[(a).n], 0, sizeof *(a).v), &(a).v[(a).n++])
#define PL_ARRAY_APPEND(a, val) (*PL_ARRAY_PUSH (a) = (val))
#define PL_ARRAY_CLEAR(a) (g_free ((a).v), (a).v = NULL, (a).n = (a).cap = 0)

G_END_DECLS
