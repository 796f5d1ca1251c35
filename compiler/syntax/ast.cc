#include "compiler/syntax/ast.h"

namespace norm::ast {

const char* relation_text(Relation r) {
  switch (r) {
    case Relation::Eq: return "=";
    case Relation::Ne: return "<>";
    case Relation::Lt: return "<";
    case Relation::Le: return "<=";
    case Relation::Gt: return ">";
    case Relation::Ge: return ">=";
    case Relation::SameType: return "<=>";
  }
  return "=";
}

}  // namespace norm::ast
