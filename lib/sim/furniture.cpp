#include "sim/furniture.h"

#include <algorithm>

#include "core/error.h"

namespace ts {

namespace {

int draw(Rng& rng, int lo, int hi) {
  return static_cast<int>(rng.uniform_int(lo, hi));
}

void add(ItemSpec& s, const std::string& kind, int u0, int v0, int z0, int u1,
         int v1, int z1) {
  s.parts.push_back({kind, u0, v0, z0, u1, v1, z1});
}

// A chair centred at u = uc, its seat over v0..v0+44; the back rest on the
// side away from the table (`back_low`: at v0, else at v0 + 44).
void add_chair(ItemSpec& s, int uc, int v0, bool back_low) {
  const int u0 = uc - 22, u1 = uc + 22, v1 = v0 + 44;
  for (const int u : {u0 + 1, u1 - 4})
    for (const int v : {v0 + 1, v1 - 4})
      add(s, "chair_leg", u, v, 0, u + 3, v + 3, 43);
  add(s, "seat", u0, v0, 43, u1, v1, 46);
  if (back_low)
    add(s, "chair_back", u0, v0, 46, u1, v0 + 4, 90);
  else
    add(s, "chair_back", u0, v1 - 4, 46, u1, v1, 90);
}

// A table top of length L (along u), depth D and height h on four legs,
// with `near` chairs on its v = 0 side and `far` on the other, evenly along
// u; a chair reaches 30 cm beyond the table edge.
ItemSpec table(const std::string& type, int L, int D, int h, int near,
               int far) {
  ItemSpec s;
  s.type = type;
  const int off = near > 0 ? 30 : 0;
  s.w = L;
  s.d = off + D + (far > 0 ? 30 : 0);
  add(s, "top", 0, off, h - 4, L, off + D, h);
  for (const int u : {4, L - 9})
    for (const int v : {off + 4, off + D - 9})
      add(s, "leg", u, v, 0, u + 5, v + 5, h - 4);
  if (L > 200) {  // long tables get a middle pair of legs
    for (const int v : {off + 4, off + D - 9})
      add(s, "leg", L / 2 - 2, v, 0, L / 2 + 3, v + 5, h - 4);
  }
  for (int k = 0; k < near; ++k)
    add_chair(s, L * (2 * k + 1) / (2 * near), 0, true);
  for (int k = 0; k < far; ++k)
    add_chair(s, L * (2 * k + 1) / (2 * far), off + D - 14, false);
  return s;
}

ItemSpec solid(const std::string& type, int w, int d, int h) {
  ItemSpec s;
  s.type = type;
  s.w = w;
  s.d = d;
  add(s, "body", 0, 0, 0, w, d, h);
  return s;
}

}  // namespace

ItemSpec make_item(const std::string& type, Rng& rng, int wall_height_cm) {
  const int H = wall_height_cm;
  if (type == "table") {
    const int L = draw(rng, 110, 180);
    const int n = L >= 150 ? 2 : 1;
    ItemSpec s = table(type, L, draw(rng, 75, 95), draw(rng, 72, 78), n, n);
    s.against_wall = false;
    return s;
  }
  if (type == "table_small") {
    ItemSpec s = table(type, draw(rng, 80, 110), draw(rng, 70, 80),
                       draw(rng, 72, 78), 1, 1);
    s.against_wall = false;
    return s;
  }
  if (type == "desk_pair") {
    const int desks = rng.chance(0.5) ? 2 : 1;
    const int L = desks * draw(rng, 120, 160);
    ItemSpec s = table(type, L, 140, draw(rng, 72, 76), desks, desks);
    s.against_wall = false;
    return s;
  }
  if (type == "meeting_table") {
    const int L = draw(rng, 240, 360);
    const int n = L / 70;
    ItemSpec s = table(type, L, draw(rng, 100, 120), draw(rng, 72, 76), n, n);
    s.against_wall = false;
    return s;
  }
  if (type == "desk") {
    const int L = draw(rng, 120, 160), D = draw(rng, 60, 75);
    ItemSpec s = table(type, L, D, draw(rng, 72, 76), 0, 1);
    if (rng.chance(0.5)) add(s, "wall_shelf", 10, 0, 160, L - 10, 25, 163);
    return s;
  }
  if (type == "lounge" || type == "sofa") {
    ItemSpec s;
    s.type = type;
    const int w = draw(rng, 180, 240), sd = draw(rng, 85, 95);
    add(s, "seat", 0, 0, 0, w, sd, 42);
    add(s, "back", 0, 0, 42, w, 20, 85);
    add(s, "arm", 0, 20, 42, 18, sd, 62);
    add(s, "arm", w - 18, 20, 42, w, sd, 62);
    s.w = w;
    s.d = sd;
    if (type == "lounge") {  // coffee table in front, on a rug
      const int cw = draw(rng, 90, 120), cd = draw(rng, 50, 60);
      const int ch = draw(rng, 40, 45);
      const int cu = (w - cw) / 2, cv = sd + 40;
      add(s, "top", cu, cv, ch - 3, cu + cw, cv + cd, ch);
      for (const int u : {cu + 3, cu + cw - 7})
        for (const int v : {cv + 3, cv + cd - 7})
          add(s, "leg", u, v, 0, u + 4, v + 4, ch - 3);
      add(s, "rug", std::max(0, cu - 30), sd + 10, 0, std::min(w, cu + cw + 30),
          cv + cd + 30, 1);
      s.d = cv + cd + 30;
    }
    return s;
  }
  if (type == "bed" || type == "single_bed") {
    ItemSpec s;
    s.type = type;
    const bool single = type == "single_bed";
    const int mw = single ? 90 : 140 + 20 * draw(rng, 0, 2);
    const int ml = draw(rng, 200, 210);
    const int left = single ? 0 : 45;
    add(s, "headboard", left, 0, 0, left + mw, 6, 100);
    add(s, "mattress", left, 6, 0, left + mw, 6 + ml, 50);
    if (!single) add(s, "nightstand", 0, 0, 0, 45, 40, 50);
    add(s, "nightstand", left + mw, 0, 0, left + mw + 45, 40, 50);
    s.w = left + mw + 45;
    s.d = 6 + ml;
    return s;
  }
  if (type == "wardrobe")
    return solid(type, draw(rng, 100, 200), draw(rng, 55, 62),
                 draw(rng, 195, std::min(225, H - 5)));
  if (type == "bookshelf") {
    ItemSpec s;
    s.type = type;
    const int w = draw(rng, 80, 120), d = draw(rng, 30, 38);
    const int h = draw(rng, 180, std::min(215, H - 5));
    add(s, "side", 0, 0, 0, 2, d, h);
    add(s, "side", w - 2, 0, 0, w, d, h);
    add(s, "back", 2, 0, 0, w - 2, 1, h);
    add(s, "plinth", 2, 1, 0, w - 2, d, 8);
    for (int k = 1; k <= 4; ++k) {
      const int z = 8 + k * (h - 10) / 5;
      add(s, "board", 2, 1, z, w - 2, d, z + 2);
    }
    add(s, "board", 2, 1, h - 2, w - 2, d, h);
    s.w = w;
    s.d = d;
    return s;
  }
  if (type == "cabinet")
    return solid(type, draw(rng, 80, 160), draw(rng, 40, 55),
                 draw(rng, 75, 95));
  if (type == "tv_stand") {
    ItemSpec s = solid(type, draw(rng, 120, 180), draw(rng, 40, 45), 0);
    const int h = draw(rng, 45, 55);
    s.parts[0].z1 = h;
    const int tw = std::min(s.w - 10, draw(rng, 90, 130));
    const int tu = (s.w - tw) / 2;
    add(s, "tv_foot", s.w / 2 - 15, 10, h, s.w / 2 + 15, 25, h + 5);
    add(s, "tv", tu, 15, h + 5, tu + tw, 20, h + 5 + draw(rng, 55, 75));
    return s;
  }
  if (type == "counter") {
    ItemSpec s;
    s.type = type;
    const int w = draw(rng, 180, 300);
    add(s, "body", 0, 0, 0, w, 60, 86);
    add(s, "worktop", 0, 0, 86, w, 62, 90);
    if (H >= 225)
      add(s, "wall_cabinet", 0, 0, 145, w, 35, std::min(215, H - 5));
    s.w = w;
    s.d = 62;
    return s;
  }
  if (type == "fridge")
    return solid(type, draw(rng, 60, 70), 65, draw(rng, 180, 200));
  if (type == "bathtub")
    return solid(type, draw(rng, 150, 170), draw(rng, 70, 75),
                 draw(rng, 55, 60));
  if (type == "vanity")
    return solid(type, draw(rng, 60, 90), draw(rng, 45, 50), 85);
  if (type == "pillar") {
    const int a = draw(rng, 30, 50);
    ItemSpec s = solid(type, a, a, H);
    s.parts[0].kind = "pillar";
    s.against_wall = false;
    return s;
  }
  if (type == "plant") {
    ItemSpec s;
    s.type = type;
    const int f = draw(rng, 50, 70), p = draw(rng, 30, 40);
    const int ph = draw(rng, 35, 45);
    const int o = (f - p) / 2;
    add(s, "pot", o, o, 0, o + p, o + p, ph);
    add(s, "foliage", 0, 0, ph, f, f, ph + draw(rng, 60, 100));
    s.w = f;
    s.d = f;
    s.against_wall = false;
    return s;
  }
  throw Error("", "unknown furniture type '" + type + "'");
}

std::vector<std::string> furniture_list(const std::string& set, double area,
                                        Rng& rng) {
  std::vector<std::string> l;
  const auto maybe = [&](double p, const char* item) {
    if (rng.chance(p)) l.push_back(item);
  };
  const auto repeat = [&](int n, const char* item) {
    for (int k = 0; k < n; ++k) l.push_back(item);
  };
  if (set == "living_room") {
    l = {"lounge|sofa", "bookshelf", "tv_stand"};
    if (area >= 16) l.push_back("table");
    maybe(0.5, "cabinet");
    maybe(0.5, "plant");
    if (area >= 30) maybe(0.6, "pillar");
    maybe(0.4, "bookshelf");
  } else if (set == "bedroom") {
    l = {"bed|single_bed", "wardrobe"};
    maybe(0.5, "cabinet");
    maybe(0.5, "desk");
    maybe(0.3, "plant");
  } else if (set == "kitchen") {
    l = {"counter", "fridge", "table_small"};
    maybe(0.3, "cabinet");
  } else if (set == "bathroom") {
    maybe(0.7, "bathtub");
    l.push_back("vanity");
    maybe(0.3, "cabinet");
  } else if (set == "study") {
    l = {"desk", "bookshelf", "bookshelf", "cabinet"};
    maybe(0.5, "plant");
  } else if (set == "dining_room") {
    l = {"table", "cabinet", "plant"};
  } else if (set == "studio") {
    l = {"bed|single_bed", "lounge|sofa", "counter", "table_small", "wardrobe"};
  } else if (set == "office") {
    repeat(std::clamp(static_cast<int>(area / 8), 1, 4), "desk");
    l.push_back("bookshelf");
    l.push_back("cabinet");
    maybe(0.4, "plant");
  } else if (set == "open_office") {
    repeat(std::clamp(static_cast<int>(area / 18), 1, 6), "desk_pair");
    repeat(2, "bookshelf");
    l.push_back("cabinet");
    maybe(0.7, "pillar");
    l.push_back("plant");
  } else if (set == "meeting_room") {
    l = {"meeting_table|table", "cabinet", "plant"};
  } else if (set == "toilet") {
    l = {"vanity"};
  } else if (set == "storage") {
    repeat(3, "bookshelf");
    repeat(2, "cabinet");
  } else if (set == "corridor") {
    maybe(0.5, "cabinet");
  } else if (set == "room") {
    l = {"cabinet", "bookshelf"};
    maybe(0.5, "table");
    maybe(0.5, "plant");
  } else {
    throw Error("", "unknown furniture set '" + set + "'");
  }
  return l;
}

}  // namespace ts
