// The JIT with LLVM 14's ORC LLJIT: one module per network, one function
// per alpha memory, `i1 (ptr to Val)`.
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/TargetSelect.h>

#include <chrono>
#include <cstddef>
#include <mutex>

#include "runtime/jit/jit.h"
#include "runtime/network.h"
#include "runtime/rete.h"

namespace norm::rt {

// The layout the generated code reads.
static_assert(offsetof(Val, kind) == 0 && offsetof(Val, aux) == 4 && sizeof(Val) == 16);
static_assert(sizeof(VKind) == 1);

struct Jit::Engine {
  std::unique_ptr<llvm::orc::LLJIT> jit;
};

Jit::~Jit() = default;
bool jit_available() {
  return true;
}

std::size_t Jit::compiled() const {
  std::size_t n = 0;
  for (AlphaFn f : alpha_) n += f != nullptr;
  return n;
}
std::size_t Jit::compiled_joins() const {
  std::size_t n = 0;
  for (JoinFn f : joins_) n += f != nullptr;
  return n;
}

namespace {

// compare()'s relations as LLVM predicates: reals ordered (`<>` unordered,
// as !(a == b)), integers signed. SameType is handled apart.
llvm::CmpInst::Predicate fpred(Rel r) {
  switch (r) {
    case Rel::Eq:
      return llvm::CmpInst::FCMP_OEQ;
    case Rel::Ne:
      return llvm::CmpInst::FCMP_UNE;
    case Rel::Lt:
      return llvm::CmpInst::FCMP_OLT;
    case Rel::Le:
      return llvm::CmpInst::FCMP_OLE;
    case Rel::Gt:
      return llvm::CmpInst::FCMP_OGT;
    default:
      return llvm::CmpInst::FCMP_OGE;
  }
}
llvm::CmpInst::Predicate ipred(Rel r) {
  switch (r) {
    case Rel::Eq:
      return llvm::CmpInst::ICMP_EQ;
    case Rel::Ne:
      return llvm::CmpInst::ICMP_NE;
    case Rel::Lt:
      return llvm::CmpInst::ICMP_SLT;
    case Rel::Le:
      return llvm::CmpInst::ICMP_SLE;
    case Rel::Gt:
      return llvm::CmpInst::ICMP_SGT;
    default:
      return llvm::CmpInst::ICMP_SGE;
  }
}

class Codegen {
 public:
  Codegen(const Network& net, llvm::LLVMContext& ctx, llvm::Module& mod)
      : net_(net), ctx_(ctx), mod_(mod), b_(ctx) {}

  // false when a test cannot be compiled exactly (the memory stays interpreted).
  bool alpha(std::uint32_t a, const std::string& name) {
    const AlphaMem& am = net_.alpha[a];
    for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests; ++i) {
      const ConstTest& ct = net_.const_tests[i];
      for (std::uint32_t k = ct.first; k < ct.first + ct.count; ++k) {
        Rel rel = ct.count == 1 ? ct.rel : Rel::Eq;
        if (net_.values[k].kind == VKind::String && rel != Rel::Eq && rel != Rel::Ne &&
            rel != Rel::SameType)
          return false;
      }
    }
    auto* i8p = llvm::PointerType::getUnqual(b_.getInt8Ty());
    auto* ft = llvm::FunctionType::get(b_.getInt1Ty(), {i8p}, false);
    auto* f = llvm::Function::Create(ft, llvm::Function::ExternalLinkage, name, mod_);
    b_.SetInsertPoint(llvm::BasicBlock::Create(ctx_, "entry", f));
    llvm::Value* p = f->getArg(0);
    kind_ = b_.CreateLoad(b_.getInt8Ty(), p, "kind");
    aux_ = b_.CreateLoad(b_.getInt32Ty(),
                         b_.CreateBitCast(b_.CreateConstGEP1_64(b_.getInt8Ty(), p, 4),
                                          llvm::PointerType::getUnqual(b_.getInt32Ty())),
                         "aux");
    bits_ = b_.CreateLoad(b_.getInt64Ty(),
                          b_.CreateBitCast(b_.CreateConstGEP1_64(b_.getInt8Ty(), p, 8),
                                           llvm::PointerType::getUnqual(b_.getInt64Ty())),
                          "bits");
    real_ = b_.CreateBitCast(bits_, b_.getDoubleTy(), "real");
    llvm::Value* all = b_.getTrue();
    for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests; ++i) {
      const ConstTest& ct = net_.const_tests[i];
      llvm::Value* t;
      if (ct.count == 1) {
        t = compare(ct.rel, net_.values[ct.first]);
      } else {
        t = b_.getFalse();
        for (std::uint32_t k = ct.first; k < ct.first + ct.count; ++k)
          t = b_.CreateOr(t, compare(Rel::Eq, net_.values[k]));
      }
      all = b_.CreateAnd(all, t);
    }
    b_.CreateRet(all);
    return true;
  }

  // join_passes of the Rete for node n: i8 (ptr wmes, ptr tokens, i32 parent, i32 wid).
  void join(std::uint32_t n, const std::string& name) {
    const Node& nd = net_.nodes[n];
    auto* i8p = llvm::PointerType::getUnqual(b_.getInt8Ty());
    auto* ft = llvm::FunctionType::get(b_.getInt8Ty(), {i8p, i8p, b_.getInt32Ty(), b_.getInt32Ty()},
                                       false);
    auto* f = llvm::Function::Create(ft, llvm::Function::ExternalLinkage, name, mod_);
    llvm::Value *wmes = f->getArg(0), *tokens = f->getArg(1), *parent = f->getArg(2),
                *wid = f->getArg(3);
    auto* fail = llvm::BasicBlock::Create(ctx_, "fail", f);
    auto* ask = llvm::BasicBlock::Create(ctx_, "ask", f);
    b_.SetInsertPoint(llvm::BasicBlock::Create(ctx_, "entry", f, fail));
    llvm::Value* w = element(wmes, wid);
    for (std::uint32_t i = nd.first_test; i < nd.first_test + nd.n_tests; ++i) {
      const JoinTest& jt = net_.join_tests[i];
      Operand lhs = jt.field == Field::Id ? id_of(w) : value_of(w);
      Operand rhs;
      if (jt.levels_up == kSelf) {
        rhs = value_of(w);
      } else {
        // ancestor(parent, levels_up): kNil on the way fails the test, as field() does
        llvm::Value* t = parent;
        for (std::uint16_t k = 0; k <= jt.levels_up; ++k) {
          llvm::Value* nil = b_.CreateICmpEQ(t, b_.getInt32(kNil));
          auto* next = llvm::BasicBlock::Create(ctx_, "walk", f, fail);
          b_.CreateCondBr(nil, fail, next);
          b_.SetInsertPoint(next);
          if (k < jt.levels_up) t = load32(tokens, t, sizeof(Token), offsetof(Token, parent));
        }
        llvm::Value* tw = load32(tokens, t, sizeof(Token), offsetof(Token, wme));
        auto* has = llvm::BasicBlock::Create(ctx_, "has", f, fail);
        b_.CreateCondBr(b_.CreateICmpEQ(tw, b_.getInt32(kNil)), fail, has);
        b_.SetInsertPoint(has);
        llvm::Value* ow = element(wmes, tw);
        rhs = jt.other == Field::Value ? value_of(ow) : id_of(ow);
      }
      // compare(lhs, rel, rhs) of norm/value.h, both at run time
      llvm::Value* same =
          b_.CreateAnd(b_.CreateICmpEQ(lhs.kind, rhs.kind), b_.CreateICmpEQ(lhs.aux, rhs.aux));
      llvm::Value* ok;
      if (jt.rel == Rel::SameType) {
        ok = same;
      } else {
        llvm::Value *lr = b_.CreateBitCast(lhs.bits, b_.getDoubleTy()),
                    *rr = b_.CreateBitCast(rhs.bits, b_.getDoubleTy());
        llvm::Value* eq = b_.CreateICmpEQ(lhs.bits, rhs.bits);
        llvm::Value* realc = b_.CreateFCmp(fpred(jt.rel), lr, rr);
        llvm::Value* intc = b_.CreateICmp(ipred(jt.rel), lhs.bits, rhs.bits);
        bool ordered = jt.rel != Rel::Eq && jt.rel != Rel::Ne;
        llvm::Value* k = lhs.kind;
        llvm::Value* is_real =
            b_.CreateICmpEQ(k, b_.getInt8(static_cast<std::uint8_t>(VKind::Real)));
        llvm::Value* is_str =
            b_.CreateICmpEQ(k, b_.getInt8(static_cast<std::uint8_t>(VKind::String)));
        llvm::Value* is_obj =
            b_.CreateICmpEQ(k, b_.getInt8(static_cast<std::uint8_t>(VKind::Object)));
        if (ordered) {
          // two different strings in order: their text decides (the interpreter)
          auto* go = llvm::BasicBlock::Create(ctx_, "go", f, fail);
          b_.CreateCondBr(b_.CreateAnd(b_.CreateAnd(same, is_str), b_.CreateNot(eq)), ask, go);
          b_.SetInsertPoint(go);
        }
        // strings and identifiers: equal or not; ordered, equal ones compare as 0
        llvm::Value* strobj;
        if (jt.rel == Rel::Eq || jt.rel == Rel::Le || jt.rel == Rel::Ge)
          strobj = eq;
        else if (jt.rel == Rel::Ne)
          strobj = b_.CreateNot(eq);
        else
          strobj = b_.getFalse();
        llvm::Value* pc = b_.CreateSelect(
            is_real, realc, b_.CreateSelect(b_.CreateOr(is_str, is_obj), strobj, intc));
        ok = b_.CreateSelect(same, pc, jt.rel == Rel::Ne ? b_.getTrue() : b_.getFalse());
      }
      auto* next = llvm::BasicBlock::Create(ctx_, "next", f, fail);
      b_.CreateCondBr(ok, next, fail);
      b_.SetInsertPoint(next);
    }
    b_.CreateRet(b_.getInt8(1));
    b_.SetInsertPoint(fail);
    b_.CreateRet(b_.getInt8(0));
    b_.SetInsertPoint(ask);
    b_.CreateRet(b_.getInt8(2));
  }

 private:
  struct Operand {
    llvm::Value *kind = nullptr, *aux = nullptr, *bits = nullptr;
  };
  llvm::Value* load32(llvm::Value* base, llvm::Value* index, std::size_t stride,
                      std::size_t offset) {
    llvm::Value* at =
        b_.CreateAdd(b_.CreateMul(b_.CreateZExt(index, b_.getInt64Ty()), b_.getInt64(stride)),
                     b_.getInt64(offset));
    llvm::Value* p = b_.CreateGEP(b_.getInt8Ty(), base, at);
    return b_.CreateLoad(b_.getInt32Ty(),
                         b_.CreateBitCast(p, llvm::PointerType::getUnqual(b_.getInt32Ty())));
  }
  llvm::Value* element(llvm::Value* wmes, llvm::Value* index) {
    llvm::Value* at = b_.CreateMul(b_.CreateZExt(index, b_.getInt64Ty()), b_.getInt64(sizeof(Wme)));
    return b_.CreateGEP(b_.getInt8Ty(), wmes, at);
  }
  Operand value_of(llvm::Value* w) {
    llvm::Value* v = b_.CreateConstGEP1_64(b_.getInt8Ty(), w, offsetof(Wme, value));
    Operand o;
    o.kind = b_.CreateLoad(b_.getInt8Ty(), v);
    o.aux = b_.CreateLoad(b_.getInt32Ty(),
                          b_.CreateBitCast(b_.CreateConstGEP1_64(b_.getInt8Ty(), v, 4),
                                           llvm::PointerType::getUnqual(b_.getInt32Ty())));
    o.bits = b_.CreateLoad(b_.getInt64Ty(),
                           b_.CreateBitCast(b_.CreateConstGEP1_64(b_.getInt8Ty(), v, 8),
                                            llvm::PointerType::getUnqual(b_.getInt64Ty())));
    return o;
  }
  Operand id_of(llvm::Value* w) {  // Val::object(w.id)
    llvm::Value* id =
        b_.CreateLoad(b_.getInt32Ty(),
                      b_.CreateBitCast(b_.CreateConstGEP1_64(b_.getInt8Ty(), w, offsetof(Wme, id)),
                                       llvm::PointerType::getUnqual(b_.getInt32Ty())));
    return {b_.getInt8(static_cast<std::uint8_t>(VKind::Object)), b_.getInt32(0),
            b_.CreateZExt(id, b_.getInt64Ty())};
  }

  // compare(v, rel, c) of norm/value.h with c known here.
  llvm::Value* compare(Rel rel, const Val& c) {
    llvm::Value* same =
        b_.CreateAnd(b_.CreateICmpEQ(kind_, b_.getInt8(static_cast<std::uint8_t>(c.kind))),
                     b_.CreateICmpEQ(aux_, b_.getInt32(c.aux)));
    if (rel == Rel::SameType) return same;
    llvm::Value* pc;
    if (c.kind == VKind::Real) {
      pc = b_.CreateFCmp(fpred(rel), real_, llvm::ConstantFP::get(b_.getDoubleTy(), c.real));
    } else if (c.kind == VKind::String || c.kind == VKind::Object) {
      llvm::Value* eq = b_.CreateICmpEQ(bits_, b_.getInt64(static_cast<std::uint64_t>(c.integer)));
      // equality only (ordered strings are left to the interpreter; identifiers have no order)
      pc = rel == Rel::Eq ? eq : rel == Rel::Ne ? b_.CreateNot(eq) : b_.getFalse();
    } else {
      pc = b_.CreateICmp(ipred(rel), bits_, b_.getInt64(static_cast<std::uint64_t>(c.integer)));
    }
    // Values of another kind: only `<>` holds.
    return b_.CreateSelect(same, pc, rel == Rel::Ne ? b_.getTrue() : b_.getFalse());
  }

  const Network& net_;
  llvm::LLVMContext& ctx_;
  llvm::Module& mod_;
  llvm::IRBuilder<> b_;
  llvm::Value *kind_ = nullptr, *aux_ = nullptr, *bits_ = nullptr, *real_ = nullptr;
};

}  // namespace

std::unique_ptr<Jit> Jit::compile(const Network& net, std::string& error) {
  auto t0 = std::chrono::steady_clock::now();
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
  });
  auto lljit = llvm::orc::LLJITBuilder().create();
  if (!lljit) {
    error = "the JIT could not start: " + llvm::toString(lljit.takeError());
    return nullptr;
  }
  auto ctx = std::make_unique<llvm::LLVMContext>();
  auto mod = std::make_unique<llvm::Module>("norm", *ctx);
  Codegen gen(net, *ctx, *mod);
  std::vector<std::string> names(net.alpha.size());
  for (std::uint32_t a = 0; a < net.alpha.size(); ++a)
    if (gen.alpha(a, "alpha" + std::to_string(a))) names[a] = "alpha" + std::to_string(a);
  // Join functions are many small ones: LLVM's time grows with the module,
  // and past a few thousand nodes compiling them takes minutes for a few
  // per cent, so large networks keep their joins interpreted.
  constexpr std::size_t kMaxJoinNodes = 3000;
  std::vector<std::string> join_names(net.nodes.size());
  for (std::uint32_t n = 0; n < net.nodes.size() && net.nodes.size() <= kMaxJoinNodes; ++n) {
    const Node& nd = net.nodes[n];
    if (nd.n_tests == 0 || (nd.kind != NodeKind::Join && nd.kind != NodeKind::Negative)) continue;
    // Offset comparisons (`<t> + 2 s`) stay interpreted: they are rare, and
    // the generated compare has no arithmetic on its operands.
    bool offset = false;
    for (std::uint32_t t = nd.first_test; t < nd.first_test + nd.n_tests; ++t) offset = offset || net.join_tests[t].offset != 0;
    if (offset) continue;
    join_names[n] = "join" + std::to_string(n);
    gen.join(n, join_names[n]);
  }
  std::string verify;
  llvm::raw_string_ostream os(verify);
  if (llvm::verifyModule(*mod, &os)) {
    error = "the JIT generated invalid code: " + os.str();
    return nullptr;
  }
  if (auto e = (*lljit)->addIRModule(llvm::orc::ThreadSafeModule(std::move(mod), std::move(ctx)))) {
    error = "the JIT could not add its code: " + llvm::toString(std::move(e));
    return nullptr;
  }
  std::unique_ptr<Jit> out(new Jit);
  out->alpha_.assign(net.alpha.size(), nullptr);
  for (std::uint32_t a = 0; a < net.alpha.size(); ++a) {
    if (names[a].empty()) continue;
    auto sym = (*lljit)->lookup(names[a]);
    if (!sym) {
      error = "the JIT could not find its code: " + llvm::toString(sym.takeError());
      return nullptr;
    }
    out->alpha_[a] = reinterpret_cast<AlphaFn>(sym->getAddress());
  }
  out->joins_.assign(net.nodes.size(), nullptr);
  for (std::uint32_t n = 0; n < net.nodes.size(); ++n) {
    if (join_names[n].empty()) continue;
    auto sym = (*lljit)->lookup(join_names[n]);
    if (!sym) {
      error = "the JIT could not find its code: " + llvm::toString(sym.takeError());
      return nullptr;
    }
    out->joins_[n] = reinterpret_cast<JoinFn>(sym->getAddress());
  }
  out->engine_ = std::make_unique<Engine>();
  out->engine_->jit = std::move(*lljit);
  out->compile_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace norm::rt
