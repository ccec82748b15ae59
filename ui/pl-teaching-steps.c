/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-teaching-steps.c: the steps of a recorded DV trace as the teaching
 * panel shows them — the recursion tree (a GtkTreeListModel of rows, one
 * per step, children in traversal order), each row's two lines and the
 * sentence that explains the current step. */
#define G_LOG_DOMAIN "pl-teaching-panel"
#include "config.h"

#include <math.h>
#include <glib/gi18n.h>

#include "pl-teaching-panel-private.h"
#include "pl-wedge.h"

/* ---- a row of the recursion tree: one trace step ---- */

struct _PlTraceRow {
  GObject parent_instance;
  guint   step;
};

G_DEFINE_FINAL_TYPE (PlTraceRow, pl_trace_row, G_TYPE_OBJECT)

static void pl_trace_row_class_init (PlTraceRowClass *klass) { }
static void pl_trace_row_init (PlTraceRow *self) { }

static PlTraceRow *
trace_row_new (guint step)
{
  PlTraceRow *row = g_object_new (PL_TYPE_TRACE_ROW, NULL);
  row->step = step;
  return row;
}

guint
_pl_trace_row_get_step (gpointer row)
{
  return PL_TRACE_ROW (row)->step;
}

static const PlDvStep *
step_at (PlTeachingPanel *self, guint i)
{
  return pl_dv_trace_get_step (self->trace, i);
}

static const char *
cell_name (PlTeachingPanel *self, guint cell)
{
  PlScene *scene = pl_document_get_scene (self->doc);
  if (scene == NULL || cell >= scene->cells.n || scene->cells.v[cell].name == NULL || !scene->cells.v[cell].name[0])
    return _("an unnamed cell");
  return scene->cells.v[cell].name;
}

static PlPortalKind
portal_kind (PlTeachingPanel *self, gint portal)
{
  PlScene *scene = pl_document_get_scene (self->doc);
  if (scene == NULL || portal < 0 || (guint) portal >= scene->portals.n)
    return PL_PORTAL_OPEN;
  return scene->portals.v[portal].kind;
}

/* "through a door", for a row. */
static const char *
portal_phrase (PlTeachingPanel *self, gint portal)
{
  switch (portal_kind (self, portal))
    {
    case PL_PORTAL_DOOR: return _("through a door");
    case PL_PORTAL_WINDOW: return _("through a window");
    case PL_PORTAL_STAIR: return _("by the stairs");
    case PL_PORTAL_OPEN: default: return _("through an opening");
    }
}

static double
wedge_degrees (const PlWedge *w)
{
  return pl_wedge_angle (w) * 180 / G_PI;
}

/* The second line of a row. */
static char *
step_detail (PlTeachingPanel *self, guint i)
{
  const PlDvStep *s = step_at (self, i);
  if (s->covered_by >= 0)
    return g_strdup_printf (_("already seen through step %d: not expanded"), s->covered_by + 1);
  if (s->portal < 0)
    return g_strdup_printf (_("the eye's cell · %u accepted, %u rejected"), s->n_accepted, s->n_rejected);
  /* TRANSLATORS: "through a door · 14.3° · 2 accepted, 5 rejected" */
  return g_strdup_printf (_("%s · %.1f° · %u accepted, %u rejected"), portal_phrase (self, s->portal),
                          wedge_degrees (&s->wedge), s->n_accepted, s->n_rejected);
}

/* What the current step means, in a sentence or two. */
char *
_pl_teaching_step_description (PlTeachingPanel *self, guint i)
{
  const PlDvStep *s = step_at (self, i);
  const char *cell = cell_name (self, s->cell);
  double deg = wedge_degrees (&s->wedge);
  if (s->covered_by >= 0)
    return g_strdup_printf (_("%s is reached again, but its wedge (%.1f°) lies inside the one step %d saw it with: "
                              "nothing new can be visible here, so the recursion stops."),
                            cell, deg, s->covered_by + 1);
  if (s->portal < 0)
    {
      g_autofree char *met = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "%u object here meets it",
                                                           "%u objects here meet it", s->n_accepted), s->n_accepted);
      g_autofree char *missed = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "%u does not", "%u do not",
                                                              s->n_rejected), s->n_rejected);
      return g_strdup_printf (_("The eye is in %s. The view wedge is %.0f° wide: %s, %s. Every passable portal "
                                "the wedge cuts is followed next."), cell, deg, met, missed);
    }
  const char *from = s->parent >= 0 ? cell_name (self, step_at (self, (guint) s->parent)->cell) : "";
  g_autofree char *how = NULL;
  switch (portal_kind (self, s->portal))
    {
    case PL_PORTAL_DOOR:
      how = g_strdup_printf (_("Through the door from %s into %s the wedge narrows to %.1f°."), from, cell, deg);
      break;
    case PL_PORTAL_WINDOW:
      how = g_strdup_printf (_("Through the window from %s into %s the wedge narrows to %.1f°."), from, cell, deg);
      break;
    case PL_PORTAL_STAIR:
      how = g_strdup_printf (_("By the stairs from %s to %s the wedge narrows to %.1f°."), from, cell, deg);
      break;
    case PL_PORTAL_OPEN:
    default:
      how = g_strdup_printf (_("Through the opening from %s into %s the wedge narrows to %.1f°."), from, cell, deg);
      break;
    }
  g_autofree char *met = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "%u object meets it", "%u objects meet it",
                                                       s->n_accepted), s->n_accepted);
  g_autofree char *missed = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "%u does not", "%u do not", s->n_rejected),
                                             s->n_rejected);
  g_autofree char *what = NULL;
  if (s->n_whole < s->n_accepted && pl_dv_trace_method (self->trace) == PL_CULL_DV_POLYGON)
    /* TRANSLATORS: "3 objects meet it (2 wholly inside; ...), 5 do not." */
    what = g_strdup_printf (_("%s (%u wholly inside; the others are tested triangle by triangle), %s."), met,
                            s->n_whole, missed);
  else
    /* TRANSLATORS: "3 objects meet it, 5 do not." */
    what = g_strdup_printf (_("%s, %s."), met, missed);
  return g_strdup_printf ("%s %s", how, what);
}

static void
build_children (PlTeachingPanel *self)
{
  guint n = pl_dv_trace_n_steps (self->trace);
  g_free (self->child_start);
  g_free (self->children);
  g_free (self->roots);
  self->child_start = g_new0 (guint, n + 1);
  self->children = g_new (guint, MAX (n, 1u));
  self->roots = g_new (guint, MAX (n, 1u));
  self->n_roots = 0;
  for (guint i = 0; i < n; i++)
    {
      gint p = step_at (self, i)->parent;
      if (p >= 0 && (guint) p < n)
        self->child_start[p + 1]++;
      else
        self->roots[self->n_roots++] = i;
    }
  for (guint i = 0; i < n; i++)
    self->child_start[i + 1] += self->child_start[i];
  g_autofree guint *fill = g_memdup2 (self->child_start, (n + 1) * sizeof (guint));
  for (guint i = 0; i < n; i++)
    {
      gint p = step_at (self, i)->parent;
      if (p >= 0 && (guint) p < n)
        self->children[fill[p]++] = i;
    }
}

static GListModel *
create_children (gpointer item, gpointer data)
{
  PlTeachingPanel *self = data;
  guint step = PL_TRACE_ROW (item)->step;
  if (!self->captured || step >= pl_dv_trace_n_steps (self->trace) ||
      self->child_start[step] == self->child_start[step + 1])
    return NULL;
  GListStore *store = g_list_store_new (PL_TYPE_TRACE_ROW);
  for (guint k = self->child_start[step]; k < self->child_start[step + 1]; k++)
    {
      g_autoptr (PlTraceRow) row = trace_row_new (self->children[k]);
      g_list_store_append (store, row);
    }
  return G_LIST_MODEL (store);
}

void
_pl_teaching_rebuild_tree (PlTeachingPanel *self)
{
  GListStore *roots = g_list_store_new (PL_TYPE_TRACE_ROW);
  if (self->captured)
    {
      build_children (self);
      for (guint k = 0; k < self->n_roots; k++)
        {
          g_autoptr (PlTraceRow) row = trace_row_new (self->roots[k]);
          g_list_store_append (roots, row);
        }
    }
  self->selecting = TRUE;
  GtkTreeListModel *tree = gtk_tree_list_model_new (G_LIST_MODEL (roots), FALSE, TRUE, create_children, self, NULL);
  gtk_single_selection_set_model (self->selection, G_LIST_MODEL (tree));
  g_clear_object (&self->tree);
  self->tree = tree;
  self->selecting = FALSE;
}

/* The position of `step` in the flattened tree, expanding its ancestors
 * when the user collapsed one. */
guint
_pl_teaching_row_position (PlTeachingPanel *self, guint step)
{
  guint chain[512], n = 0;
  for (gint s = (gint) step; s >= 0 && n < G_N_ELEMENTS (chain); s = step_at (self, (guint) s)->parent)
    chain[n++] = (guint) s;
  guint pos = GTK_INVALID_LIST_POSITION;
  for (guint k = n; k-- > 0;)
    {
      pos = GTK_INVALID_LIST_POSITION;
      guint items = g_list_model_get_n_items (G_LIST_MODEL (self->tree));
      for (guint i = 0; i < items; i++)
        {
          g_autoptr (GtkTreeListRow) row = gtk_tree_list_model_get_row (self->tree, i);
          g_autoptr (PlTraceRow) item = gtk_tree_list_row_get_item (row);
          if (item->step == chain[k])
            {
              pos = i;
              if (k > 0)
                gtk_tree_list_row_set_expanded (row, TRUE);
              break;
            }
        }
      if (pos == GTK_INVALID_LIST_POSITION)
        break;
    }
  return pos;
}

void
_pl_teaching_setup_row (GtkSignalListItemFactory *factory, GtkListItem *item, gpointer data)
{
  GtkWidget *expander = gtk_tree_expander_new ();
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 0);
  GtkWidget *title = gtk_label_new ("");
  GtkWidget *detail = gtk_label_new ("");
  gtk_label_set_xalign (GTK_LABEL (title), 0);
  gtk_label_set_xalign (GTK_LABEL (detail), 0);
  gtk_label_set_ellipsize (GTK_LABEL (title), PANGO_ELLIPSIZE_END);
  gtk_label_set_ellipsize (GTK_LABEL (detail), PANGO_ELLIPSIZE_END);
  gtk_widget_add_css_class (detail, "dim-label");
  gtk_widget_add_css_class (detail, "caption");
  gtk_box_append (GTK_BOX (box), title);
  gtk_box_append (GTK_BOX (box), detail);
  gtk_tree_expander_set_child (GTK_TREE_EXPANDER (expander), box);
  gtk_list_item_set_child (item, expander);
}

void
_pl_teaching_bind_row (GtkSignalListItemFactory *factory, GtkListItem *item, gpointer data)
{
  PlTeachingPanel *self = data;
  GtkTreeExpander *expander = GTK_TREE_EXPANDER (gtk_list_item_get_child (item));
  GtkTreeListRow *row = gtk_list_item_get_item (item);
  gtk_tree_expander_set_list_row (expander, row);
  PlTraceRow *r = gtk_tree_list_row_get_item (row);
  GtkWidget *box = gtk_tree_expander_get_child (expander);
  GtkWidget *title = gtk_widget_get_first_child (box), *detail = gtk_widget_get_last_child (box);
  if (self->captured && r->step < pl_dv_trace_n_steps (self->trace))
    {
      g_autofree char *t = g_strdup_printf ("%u. %s", r->step + 1, cell_name (self, step_at (self, r->step)->cell));
      g_autofree char *d = step_detail (self, r->step);
      gtk_label_set_label (GTK_LABEL (title), t);
      gtk_label_set_label (GTK_LABEL (detail), d);
    }
  g_object_unref (r);
}
