// The decision matrix the thesis drew by hand (its Table II), computed:
// for each pair of operators `>` `<` `=` from the preferences (explicit or
// implied by tiers), `X` when no working memory proposes both, `-` on the
// diagonal, `?` when they can be proposed together and nothing orders them,
// `!` when their preferences contradict each other.
#pragma once

#include <string>
#include <vector>

#include "compiler/analysis/analysis.h"

namespace norm {

struct Matrix {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> cell;  // [row][column]
  std::vector<std::vector<std::string>> why;   // a witness or a reason, per cell
};

Matrix build_matrix(const Program& p, const Analysis& a);
std::string matrix_text(const Matrix& m);
std::string matrix_markdown(const Matrix& m);
std::string matrix_csv(const Matrix& m);
std::string matrix_json(const Matrix& m);
std::string matrix_html(const Matrix& m, const std::string& title);

// Compares with a matrix made by hand, as CSV in the format matrix_csv
// writes (a missing cell is read from its mirror: > and <, = and X swap as
// they should). Returns Markdown: both matrices cell by cell and every
// difference explained with its witness; `error` is set on a bad CSV, and
// `differ` to the number of pairs that differ.
std::string matrix_compare_markdown(const Matrix& m, const std::string& csv, std::string& error,
                                    std::size_t& differ);

}  // namespace norm
