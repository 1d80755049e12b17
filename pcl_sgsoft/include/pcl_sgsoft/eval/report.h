/**
 * \file report.h
 * \brief Benchmark reports: JSON and a Markdown table (the PNG curves: vis/line_plot.h).
 */
#pragma once

#include <pcl_sgsoft/eval/evaluation.h>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Writes every result (summary, curve and per-pair figures) as JSON. */
void
writeJsonReport (const std::string& path, const std::vector<DatasetResult>& results);

/** \brief A Markdown table: dataset, method, pairs, mean and median error x100, flip rate, time per pair. */
std::string
markdownTable (const std::vector<DatasetResult>& results);

/** \brief Date, host and core count, for stamping reports. */
std::string
machineDescription ();

} // namespace sgsoft
} // namespace pcl
