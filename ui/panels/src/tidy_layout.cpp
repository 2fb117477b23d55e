#include "lgp/ui/tidy_layout.hpp"

#include <cassert>
#include <cstddef>

namespace lgp::ui {
namespace {

using Node = TidyWorkspace::Node;

// Buchheim-Walker over breadth-first ids (a node's children are consecutive ids, so the walks
// read memory mostly in order; on a random 100,000-node tree the input's ids took about 1.4x as
// long, measured before the workspace was kept between calls). The paper's recursive first walk
// (children before parents) runs over the ids backwards, its second walk (parents before
// children) forwards. In the paper FIRSTWALK(w) sets w's preliminary x from its left sibling
// and then APPORTION(w) runs; the part of FIRSTWALK that looks at w's children (their
// apportioning, EXECUTESHIFTS, the midpoint) does not depend on w's siblings, so it runs at w's
// own turn, and the part that looks at the left sibling (place) at w's parent's turn, just
// before APPORTION(w): the paper's operations on each node in the paper's order.
struct Walk {
  std::vector<Node>& t;
  TidyOptions o;

  int nextLeft(int v) const { return t[v].count ? t[v].first : t[v].thread; }
  int nextRight(int v) const { return t[v].count ? t[v].first + t[v].count - 1 : t[v].thread; }
  int leftSibling(int v) const { return v > 0 && t[t[v].parent].first < v ? v - 1 : -1; }
  int number(int v) const { return v - t[t[v].parent].first; }
  double distance(int a, int b) const {
    return t[a].half + t[b].half + (t[a].parent == t[b].parent ? o.siblingGap : o.subtreeGap);
  }

  // FIRSTWALK's tail for w: its preliminary x from its left sibling (final, shifts included,
  // when this runs) or from its children's midpoint.
  void place(int w) {
    const int l = leftSibling(w);
    if (t[w].count == 0) {
      t[w].prelim = l >= 0 ? t[l].prelim + distance(l, w) : 0.0;
    } else if (l >= 0) {
      t[w].prelim = t[l].prelim + distance(l, w);
      t[w].mod = t[w].prelim - t[w].mid;
    } else {
      t[w].prelim = t[w].mid;
    }
  }

  void moveSubtree(int wl, int wr, double s) {
    const double subtrees = number(wr) - number(wl);
    t[wr].change -= s / subtrees;
    t[wr].shift += s;
    t[wl].change += s / subtrees;
    t[wr].prelim += s;
    t[wr].mod += s;
  }

  // Pushes v's subtree right of its left siblings' subtrees, level by level down the facing
  // contours (threads join a contour across subtrees of different depths); the push is spread
  // over the smaller siblings between (moveSubtree, executeShifts).
  int apportion(int v, int defaultAncestor) {
    const int w = leftSibling(v);
    if (w < 0) return defaultAncestor;
    int vir = v, vor = v, vil = w, vol = t[t[v].parent].first;
    double sir = t[vir].mod, sor = t[vor].mod, sil = t[vil].mod, sol = t[vol].mod;
    while (nextRight(vil) >= 0 && nextLeft(vir) >= 0) {
      vil = nextRight(vil);
      vir = nextLeft(vir);
      vol = nextLeft(vol);
      vor = nextRight(vor);
      t[vor].ancestor = v;
      const double s = (t[vil].prelim + sil) - (t[vir].prelim + sir) + distance(vil, vir);
      if (s > 0) {
        const int a = t[t[vil].ancestor].parent == t[v].parent ? t[vil].ancestor : defaultAncestor;
        moveSubtree(a, v, s);
        sir += s;
        sor += s;
      }
      sil += t[vil].mod;
      sir += t[vir].mod;
      sol += t[vol].mod;
      sor += t[vor].mod;
    }
    if (nextRight(vil) >= 0 && nextRight(vor) < 0) {
      t[vor].thread = nextRight(vil);
      t[vor].mod += sil - sor;
    }
    if (nextLeft(vir) >= 0 && nextLeft(vol) < 0) {
      t[vol].thread = nextLeft(vir);
      t[vol].mod += sir - sol;
      defaultAncestor = v;
    }
    return defaultAncestor;
  }

  void executeShifts(int v) {
    double s = 0, c = 0;
    for (int w = t[v].first + t[v].count - 1; w >= t[v].first; --w) {
      t[w].prelim += s;
      t[w].mod += s;
      c += t[w].change;
      s += t[w].shift + c;
    }
  }
};

}  // namespace

void tidyLayout(const std::vector<int>& parent, const std::vector<float>& halfWidth,
                const TidyOptions& options, TidyWorkspace* ws, std::vector<float>* x) {
  const int n = static_cast<int>(parent.size());
  assert(halfWidth.size() == parent.size());
  x->assign(n, 0.f);
  if (n == 0) return;
  assert(parent[0] == -1);

  // Children lists of the input (counting sort by parent), then breadth-first ids.
  std::vector<int>& first = ws->first;
  std::vector<int>& kids = ws->kids;
  first.assign(n + 1, 0);
  kids.resize(n);
  for (int i = 1; i < n; ++i) {
    assert(parent[i] >= 0 && parent[i] < i);
    ++first[parent[i] + 1];
  }
  for (int i = 0; i < n; ++i) first[i + 1] += first[i];
  for (int i = 1; i < n; ++i) kids[first[parent[i]]++] = i;  // first[p] ends at p's end ...
  for (int i = n; i > 0; --i) first[i] = first[i - 1];       // ... shift back to the starts
  first[0] = 0;
  std::vector<int>& order = ws->order;  // breadth-first id -> input id
  order.resize(n);
  order[0] = 0;
  std::vector<Node>& t = ws->nodes;
  t.assign(n, Node{0, 0, 0, 0, 0, -1, 0, 0, -1, 0, 0.f});
  int next = 1;
  for (int b = 0; b < n; ++b) {
    const int v = order[b];
    t[b].half = halfWidth[v];
    t[b].ancestor = b;
    t[b].first = next;
    t[b].count = first[v + 1] - first[v];
    for (int k = first[v]; k < first[v + 1]; ++k) {
      t[next].parent = b;
      order[next++] = kids[k];
    }
  }

  Walk walk{t, options};
  for (int v = n - 1; v >= 0; --v) {
    if (t[v].count == 0) continue;
    int defaultAncestor = t[v].first;
    const int end = t[v].first + t[v].count;
    for (int w = t[v].first; w < end; ++w) {
      walk.place(w);
      defaultAncestor = walk.apportion(w, defaultAncestor);
    }
    walk.executeShifts(v);
    t[v].mid = 0.5 * (t[t[v].first].prelim + t[end - 1].prelim);
  }
  walk.place(0);

  // Second walk: x = prelim + the mods of the ancestors; the root at 0.
  std::vector<double>& modSum = ws->modSum;
  modSum.assign(n, 0.0);
  for (int v = 0; v < n; ++v) {
    for (int w = t[v].first; w < t[v].first + t[v].count; ++w) modSum[w] = modSum[v] + t[v].mod;
    (*x)[order[v]] = static_cast<float>(t[v].prelim + modSum[v] - t[0].prelim);
  }
}

std::vector<float> tidyLayout(const std::vector<int>& parent, const std::vector<float>& halfWidth,
                              const TidyOptions& options) {
  TidyWorkspace ws;
  std::vector<float> x;
  tidyLayout(parent, halfWidth, options, &ws, &x);
  return x;
}

}  // namespace lgp::ui
