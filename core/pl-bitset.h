/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-bitset.h: fixed-size bitsets. All bit access goes through these helpers. */
#pragma once

#include <glib.h>
#include <string.h>

G_BEGIN_DECLS

typedef struct {
  guint64 *words;
  guint    n_bits;
} PlBitset;

static inline guint pl_bitset_words_for (guint n_bits) { return (n_bits + 63) / 64; }

static inline void pl_bitset_init (PlBitset *b, guint n_bits)
{
  b->n_bits = n_bits;
  b->words = g_new0 (guint64, MAX (pl_bitset_words_for (n_bits), 1u));
}
static inline void pl_bitset_clear (PlBitset *b) { g_clear_pointer (&b->words, g_free); b->n_bits = 0; }
static inline void pl_bitset_reset (PlBitset *b)
{
  memset (b->words, 0, MAX (pl_bitset_words_for (b->n_bits), 1u) * sizeof (guint64));
}
static inline void pl_bitset_set (PlBitset *b, guint i) { b->words[i >> 6] |= G_GUINT64_CONSTANT (1) << (i & 63); }
static inline void pl_bitset_unset (PlBitset *b, guint i) { b->words[i >> 6] &= ~(G_GUINT64_CONSTANT (1) << (i & 63)); }
static inline gboolean pl_bitset_get (const PlBitset *b, guint i) { return (b->words[i >> 6] >> (i & 63)) & 1; }
static inline guint pl_bitset_count (const PlBitset *b)
{
  guint n = 0;
  for (guint w = 0; w < pl_bitset_words_for (b->n_bits); w++)
    n += (guint) __builtin_popcountll (b->words[w]);
  return n;
}
static inline gsize pl_bitset_bytes (const PlBitset *b) { return pl_bitset_words_for (b->n_bits) * sizeof (guint64); }
/* The first set bit at index >= from, or n_bits when there is none:
 * for (guint i = pl_bitset_next_set (b, 0); i < b->n_bits; i = pl_bitset_next_set (b, i + 1)). */
static inline guint pl_bitset_next_set (const PlBitset *b, guint from)
{
  if (from >= b->n_bits)
    return b->n_bits;
  guint w = from >> 6;
  guint64 word = b->words[w] & (~G_GUINT64_CONSTANT (0) << (from & 63));
  guint nw = pl_bitset_words_for (b->n_bits);
  while (word == 0)
    {
      if (++w >= nw)
        return b->n_bits;
      word = b->words[w];
    }
  guint i = (w << 6) + (guint) __builtin_ctzll (word);
  return i < b->n_bits ? i : b->n_bits;
}

G_END_DECLS
