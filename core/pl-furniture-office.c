/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-furniture"
#include "config.h"

#include <math.h>

#include "pl-furniture-parts.h"

/* Office furniture: desk, office chair, chair, meeting table, computer,
 * printer, whiteboard, filing cabinet. Dimensions follow common European
 * office sizes (EN 527 desks at 74 cm, 160 × 80 cm tops). */

static PlVec3 v3 (double x, double y, double z) { return pl_vec3 (x, y, z); }

/* A 160 × 80 cm desk: a drawer pedestal at −x (the sitter's right), two
 * steel legs at +x, a modesty panel at the back. */
void
pl_furniture_build_desk (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double top = 0.74, ply = 0.025;
  pl_mesh_add_chamfer_box (m, v3 (-0.8, -0.4, top - ply), v3 (0.8, 0.4, top), 0.004, MAT_LAMINATE);
  /* Pedestal: carcass and three drawer fronts with handles. */
  pl_mesh_add_box (m, v3 (-0.78, -0.36, 0.02), v3 (-0.36, 0.33, top - ply), MAT_MELAMINE);
  const double fronts[3][2] = { { 0.03, 0.27 }, { 0.28, 0.48 }, { 0.49, 0.705 } };
  for (int i = 0; i < 3; i++)
    {
      pl_mesh_add_box (m, v3 (-0.775, 0.33, fronts[i][0]), v3 (-0.365, 0.35, fronts[i][1]), MAT_OAK);
      pl_furniture_bar_handle (m, v3 (-0.57, 0.35, fronts[i][1] - 0.045), 0.16, FALSE, MAT_CHROME);
    }
  /* Right-hand legs and the modesty panel between them and the pedestal. */
  for (int k = -1; k <= 1; k += 2)
    pl_mesh_add_cylinder (m, 0.74, 0.33 * k, 0, top - ply, 0.025, 0.025, 10, MAT_STEEL);
  pl_mesh_add_box (m, v3 (-0.36, -0.37, 0.32), v3 (0.715, -0.35, top - ply), MAT_OAK);
  pl_furniture_finish (t, top, 0.8, 0.4);
}

/* Office swivel chair: a five-star base on casters, a gas lift, the seat on
 * its tilt mechanism, a reclined back on a spine, and two armrests. */
void
pl_furniture_build_office_chair (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  PlMesh leg = { 0 };
  /* One star leg along +x, tapering from the hub, with its caster. */
  const PlVec2 leg_side[4] = { { 0.04, 0.055 }, { 0.29, 0.062 }, { 0.29, 0.085 }, { 0.04, 0.105 } };
  pl_mesh_add_prism (&leg, leg_side, 4, 1, -0.022, 0.022, MAT_PLASTIC_BLK);
  pl_mesh_add_hcylinder (&leg, v3 (0.28, 0, 0.03), 1, 0.036, 0.03, 6, MAT_RUBBER);
  /* The first leg points to the front so the back's overhang balances it. */
  for (int i = 0; i < 5; i++)
    pl_mesh_append_transformed (m, &leg, v3 (1, 1, 1), G_PI / 2 + i * 2 * G_PI / 5, v3 (0, 0, 0));
  pl_mesh_clear (&leg);
  pl_mesh_add_cylinder (m, 0, 0, 0.05, 0.11, 0.05, 0.045, 8, MAT_PLASTIC_BLK);
  /* Gas lift: the wide cylinder and its narrower piston. */
  const PlVec2 lift[4] = { { 0.026, 0.11 }, { 0.026, 0.30 }, { 0.017, 0.30 }, { 0.017, 0.41 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), lift, 4, FALSE, 8, MAT_CHROME);
  pl_mesh_add_box (m, v3 (-0.10, -0.11, 0.41), v3 (0.10, 0.09, 0.45), MAT_DARK_METAL);
  const double seat_top = 0.51;
  pl_mesh_add_chamfer_box (m, v3 (-0.245, -0.23, 0.45), v3 (0.245, 0.25, seat_top), 0.025, MAT_FABRIC_BLUE);
  /* Spine from the mechanism to the back, then the back reclined 8°. */
  pl_mesh_add_box (m, v3 (-0.03, -0.27, 0.43), v3 (0.03, -0.11, 0.46), MAT_PLASTIC_BLK);
  PlMesh back = { 0 };
  pl_mesh_add_box (&back, v3 (-0.03, -0.275, 0.43), v3 (0.03, -0.25, 0.70), MAT_PLASTIC_BLK);
  pl_mesh_add_chamfer_box (&back, v3 (-0.225, -0.30, 0.58), v3 (0.225, -0.245, 1.06), 0.025, MAT_FABRIC_BLUE);
  pl_furniture_append_pitched (m, &back, 8 * G_PI / 180, v3 (0, -0.26, 0.45));
  pl_mesh_clear (&back);
  /* Armrests: a post from under the seat and a pad. */
  for (int k = -1; k <= 1; k += 2)
    {
      double x = 0.265 * k;
      pl_mesh_add_box (m, v3 (x - 0.012, -0.06, 0.44), v3 (x + 0.012, -0.02, 0.66), MAT_PLASTIC_BLK);
      pl_mesh_add_box (m, v3 (k < 0 ? x - 0.012 : 0.245, -0.04, 0.44),
                       v3 (k < 0 ? -0.245 : x + 0.012, -0.01, 0.46), MAT_PLASTIC_BLK);
      pl_mesh_add_chamfer_box (m, v3 (x - 0.035, -0.15, 0.66), v3 (x + 0.035, 0.10, 0.685), 0.01, MAT_PLASTIC_BLK);
    }
  pl_furniture_finish (t, 0, 0, 0);
}

/* A visitor chair: tubular steel frame, wooden seat and back. */
void
pl_furniture_build_chair (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double seat = 0.45, r = 0.012;
  pl_mesh_add_chamfer_box (m, v3 (-0.225, -0.22, seat - 0.03), v3 (0.225, 0.25, seat), 0.01, MAT_BEECH);
  for (int k = -1; k <= 1; k += 2)
    {
      double x = 0.2 * k;
      pl_mesh_add_cylinder (m, x, 0.21, 0, seat - 0.03, r, r, 8, MAT_CHROME);     /* front leg */
      pl_mesh_add_cylinder (m, x, -0.20, 0, 0.86, r, r, 8, MAT_CHROME);           /* back leg and post */
      pl_mesh_add_hcylinder (m, v3 (x, 0.005, 0.16), 1, 0.41, 0.008, 6, MAT_CHROME);
    }
  pl_mesh_add_hcylinder (m, v3 (0, -0.20, 0.25), 0, 0.4, 0.008, 6, MAT_CHROME);
  pl_mesh_add_chamfer_box (m, v3 (-0.215, -0.225, 0.60), v3 (0.215, -0.20, 0.84), 0.008, MAT_BEECH);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A 200 × 100 cm meeting table on four round legs with an apron. */
void
pl_furniture_build_table (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double top = 0.74, ply = 0.03;
  pl_mesh_add_chamfer_box (m, v3 (-1.0, -0.5, top - ply), v3 (1.0, 0.5, top), 0.006, MAT_OAK);
  pl_mesh_add_box (m, v3 (-0.86, 0.36, 0.62), v3 (0.86, 0.38, top - ply), MAT_OAK);
  pl_mesh_add_box (m, v3 (-0.86, -0.38, 0.62), v3 (0.86, -0.36, top - ply), MAT_OAK);
  pl_mesh_add_box (m, v3 (0.86, -0.38, 0.62), v3 (0.88, 0.38, top - ply), MAT_OAK);
  pl_mesh_add_box (m, v3 (-0.88, -0.38, 0.62), v3 (-0.86, 0.38, top - ply), MAT_OAK);
  for (int i = 0; i < 4; i++)
    pl_mesh_add_cylinder (m, i & 1 ? 0.9 : -0.9, i & 2 ? 0.4 : -0.4, 0, top - ply, 0.028, 0.032, 12, MAT_STEEL);
  pl_furniture_finish (t, top, 1.0, 0.5);
}

/* A desktop computer as it stands on a desk: a 24" monitor on its stand, a
 * keyboard and mouse in front, the tower to the right. */
void
pl_furniture_build_computer (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double mx = -0.10;
  /* Monitor: base plate, neck, panel and the screen face on its front. */
  pl_mesh_add_chamfer_box (m, v3 (mx - 0.12, -0.27, 0), v3 (mx + 0.12, -0.09, 0.016), 0.005, MAT_PLASTIC_BLK);
  pl_mesh_add_box (m, v3 (mx - 0.035, -0.23, 0.016), v3 (mx + 0.035, -0.205, 0.26), MAT_PLASTIC_BLK);
  pl_mesh_add_chamfer_box (m, v3 (mx - 0.28, -0.205, 0.13), v3 (mx + 0.28, -0.16, 0.47), 0.008, MAT_PLASTIC_BLK);
  pl_mesh_add_box (m, v3 (mx - 0.265, -0.16, 0.145), v3 (mx + 0.265, -0.155, 0.455), MAT_SCREEN);
  /* Keyboard: a wedge with five key rows and a number pad. */
  const PlVec2 wedge[4] = { { 0.07, 0 }, { 0.225, 0 }, { 0.225, 0.016 }, { 0.07, 0.03 } };
  pl_mesh_add_prism (m, wedge, 4, 0, mx - 0.22, mx + 0.22, MAT_PLASTIC_GREY);
  for (int row = 0; row < 5; row++)
    {
      double y0 = 0.085 + row * 0.026, z = 0.03 - 0.014 * (y0 + 0.013 - 0.07) / 0.155;
      pl_mesh_add_box (m, v3 (mx - 0.205, y0, z - 0.004), v3 (mx + 0.09, y0 + 0.021, z + 0.006), MAT_PLASTIC_WHT);
    }
  pl_mesh_add_box (m, v3 (mx + 0.115, 0.085, 0.012), v3 (mx + 0.205, 0.21, 0.03), MAT_PLASTIC_WHT);
  pl_mesh_add_chamfer_box (m, v3 (0.17, 0.12, 0), v3 (0.23, 0.225, 0.035), 0.012, MAT_PLASTIC_GREY);
  /* Tower: case, darker front panel, drive bay and power button. */
  pl_mesh_add_box (m, v3 (0.20, -0.27, 0.01), v3 (0.39, 0.09, 0.44), MAT_PLASTIC_GREY);
  for (int i = 0; i < 4; i++)
    {
      double x = i & 1 ? 0.36 : 0.21, y = i & 2 ? 0.05 : -0.26;
      pl_mesh_add_box (m, v3 (x, y, 0), v3 (x + 0.02, y + 0.03, 0.01), MAT_RUBBER);
    }
  pl_mesh_add_box (m, v3 (0.205, 0.09, 0.015), v3 (0.385, 0.1, 0.435), MAT_PLASTIC_BLK);
  pl_mesh_add_box (m, v3 (0.22, 0.1, 0.34), v3 (0.37, 0.104, 0.38), MAT_PLASTIC_GREY);
  pl_mesh_add_hcylinder (m, v3 (0.295, 0.103, 0.405), 1, 0.006, 0.011, 8, MAT_PLASTIC_GREY);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A desktop laser printer with a front paper tray, a sloped output tray
 * on top and a control panel. */
void
pl_furniture_build_printer (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  pl_mesh_add_box (m, v3 (-0.20, -0.19, 0), v3 (0.20, 0.17, 0.025), MAT_PLASTIC_GREY);
  pl_mesh_add_chamfer_box (m, v3 (-0.21, -0.205, 0.02), v3 (0.21, 0.185, 0.30), 0.015, MAT_PLASTIC_WHT);
  pl_mesh_add_box (m, v3 (-0.19, 0.185, 0.03), v3 (0.19, 0.205, 0.11), MAT_PLASTIC_WHT);
  pl_mesh_add_box (m, v3 (-0.06, 0.205, 0.085), v3 (0.06, 0.21, 0.10), MAT_PLASTIC_GREY);
  /* Output tray sloping down toward the back, a printed sheet lying on it. */
  const PlVec2 tray[3] = { { -0.16, 0.30 }, { 0.08, 0.30 }, { 0.08, 0.318 } };
  pl_mesh_add_prism (m, tray, 3, 0, -0.16, 0.06, MAT_PLASTIC_GREY);
  double slope = 0.018 / 0.24, y0 = -0.14, y1 = 0.0;
  const PlVec2 sheet[4] = { { y0, 0.30 + slope * (y0 + 0.16) }, { y1, 0.30 + slope * (y1 + 0.16) },
                            { y1, 0.303 + slope * (y1 + 0.16) }, { y0, 0.303 + slope * (y0 + 0.16) } };
  pl_mesh_add_prism (m, sheet, 4, 0, -0.105, 0.045, MAT_PAPER);
  /* Control panel on the front right: a wedge sloping to the front, a
   * display and four keys standing out of it. */
  const PlVec2 panel[4] = { { 0.09, 0.30 }, { 0.175, 0.30 }, { 0.175, 0.31 }, { 0.09, 0.325 } };
  pl_mesh_add_prism (m, panel, 4, 0, 0.08, 0.20, MAT_PLASTIC_GREY);
  pl_mesh_add_box (m, v3 (0.14, 0.10, 0.316), v3 (0.195, 0.13, 0.326), MAT_SCREEN);
  for (int i = 0; i < 4; i++)
    pl_mesh_add_cylinder (m, 0.10 + 0.02 * (i & 1), 0.145 + 0.02 * (i >> 1), 0.30, 0.319 - 0.003 * (i >> 1),
                          0.006, 0.006, 6, i == 3 ? MAT_LEAF : MAT_PLASTIC_BLK);
  /* Vent slots on both sides. */
  for (int k = -1; k <= 1; k += 2)
    for (int i = 0; i < 3; i++)
      {
        double x0 = k < 0 ? -0.212 : 0.205, ys = -0.15 + 0.05 * i;
        pl_mesh_add_box (m, v3 (x0, ys, 0.16), v3 (x0 + 0.007, ys + 0.03, 0.24), MAT_PLASTIC_GREY);
      }
  pl_furniture_finish (t, 0, 0, 0);
}

/* A mobile whiteboard, 180 × 120 cm, on two uprights with castored feet. */
void
pl_furniture_build_whiteboard (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double z0 = 0.75, z1 = 1.95, hw = 0.9, f = 0.02;
  pl_mesh_add_box (m, v3 (-hw + f, -0.008, z0 + f), v3 (hw - f, 0.008, z1 - f), MAT_BOARD_WHITE);
  pl_mesh_add_box (m, v3 (-hw, -0.012, z1 - f), v3 (hw, 0.012, z1), MAT_ALUMINIUM);
  pl_mesh_add_box (m, v3 (-hw, -0.012, z0), v3 (hw, 0.012, z0 + f), MAT_ALUMINIUM);
  pl_mesh_add_box (m, v3 (-hw, -0.012, z0 + f), v3 (-hw + f, 0.012, z1 - f), MAT_ALUMINIUM);
  pl_mesh_add_box (m, v3 (hw - f, -0.012, z0 + f), v3 (hw, 0.012, z1 - f), MAT_ALUMINIUM);
  /* Marker tray with a lip, three markers and an eraser. */
  pl_mesh_add_box (m, v3 (-0.45, 0.012, z0 - 0.01), v3 (0.45, 0.07, z0 + 0.005), MAT_ALUMINIUM);
  pl_mesh_add_box (m, v3 (-0.45, 0.062, z0 + 0.005), v3 (0.45, 0.07, z0 + 0.02), MAT_ALUMINIUM);
  const guint8 *ink[3] = { MAT_PLASTIC_BLK, MAT_FABRIC_RED, MAT_FABRIC_BLUE };
  for (int i = 0; i < 3; i++)
    pl_mesh_add_hcylinder (m, v3 (-0.30 + 0.15 * i, 0.04, z0 + 0.014), 0, 0.13, 0.009, 6, ink[i]);
  pl_mesh_add_box (m, v3 (0.18, 0.022, z0 + 0.005), v3 (0.33, 0.058, z0 + 0.035), MAT_PLASTIC_BLK);
  /* Stand: uprights, feet and a caster under each end of the feet. */
  for (int k = -1; k <= 1; k += 2)
    {
      double x0 = k < 0 ? -hw - 0.035 : hw, x1 = x0 + 0.035;
      pl_mesh_add_box (m, v3 (x0, -0.02, 0.08), v3 (x1, 0.02, z1 + 0.03), MAT_STEEL_PAINT);
      pl_mesh_add_box (m, v3 (x0, -0.30, 0.06), v3 (x1, 0.30, 0.10), MAT_STEEL_PAINT);
      for (int j = -1; j <= 1; j += 2)
        pl_mesh_add_hcylinder (m, v3 ((x0 + x1) / 2, 0.26 * j, 0.03), 0, 0.025, 0.03, 8, MAT_RUBBER);
    }
  pl_furniture_finish (t, 0, 0, 0);
}

/* A four-drawer steel filing cabinet for A4 hanging files. The carcass sits
 * 1.75 cm back so the handles' reach is balanced about the origin. */
void
pl_furniture_build_filing_cabinet (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.235, back = -0.3175, face = 0.2725, h = 1.32;
  pl_mesh_add_box (m, v3 (-hx, back, 0), v3 (hx, face, h), MAT_STEEL_PAINT);
  for (int i = 0; i < 4; i++)
    {
      double z0 = 0.03 + i * 0.32, z1 = z0 + 0.31;
      pl_mesh_add_box (m, v3 (-hx + 0.005, face, z0), v3 (hx - 0.005, face + 0.015, z1), MAT_STEEL_PAINT);
      pl_furniture_bar_handle (m, v3 (0, face + 0.015, z1 - 0.06), 0.2, FALSE, MAT_CHROME);
      pl_mesh_add_box (m, v3 (-0.05, face + 0.015, z1 - 0.035), v3 (0.05, face + 0.019, z1 - 0.015), MAT_CHROME);
    }
  pl_furniture_finish (t, h, hx, face);
}
