#include "norm/value.h"

namespace norm::rt {

bool compare(const Val& a, Rel rel, const Val& b, StringOrder order, const void* ctx) {
  if (rel == Rel::SameType) return a.kind == b.kind && a.aux == b.aux;
  if (a.kind != b.kind || a.aux != b.aux) return rel == Rel::Ne;
  int c = 0;
  switch (a.kind) {
    case VKind::Real: c = a.real < b.real ? -1 : a.real > b.real ? 1 : 0; break;
    case VKind::String:
      if (a.integer == b.integer) c = 0;
      else if (rel == Rel::Eq || rel == Rel::Ne || !order) c = a.integer < b.integer ? -1 : 1;
      else c = order(ctx, a.integer, b.integer);
      if (rel != Rel::Eq && rel != Rel::Ne && !order) return false;
      break;
    case VKind::Object:  // identifiers are equal or not; they have no order
      if (rel != Rel::Eq && rel != Rel::Ne) return false;
      c = a.integer == b.integer ? 0 : 1;
      break;
    default: c = a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0; break;
  }
  switch (rel) {
    case Rel::Eq: return c == 0;
    case Rel::Ne: return c != 0;
    case Rel::Lt: return c < 0;
    case Rel::Le: return c <= 0;
    case Rel::Gt: return c > 0;
    case Rel::Ge: return c >= 0;
    case Rel::SameType: return true;
  }
  return false;
}

}  // namespace norm::rt
