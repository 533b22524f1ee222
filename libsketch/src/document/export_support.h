// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: what every export needs: the evaluated curve points of each stroke.
#pragma once

#include <string>
#include <vector>

#include "sketch/document/document.h"
#include "sketch/document/exports.h"

namespace sketch {

/// pieces[k] of one stroke, evaluated.
using StrokePoints = std::vector<std::vector<CurvePoint>>;

std::vector<StrokePoints> evaluate_document(const Document& document, const ExportOptions& options);

/// Shortest text that reads back as the same double ("%.17g" trimmed).
std::string number_text(double v);

/// A CSV field in double quotes, inner quotes doubled.
std::string csv_quoted(const std::string& s);

}  // namespace sketch
