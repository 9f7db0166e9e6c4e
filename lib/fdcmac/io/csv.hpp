// CSV text of a Table: one header line, comma-separated, numbers in shortest round-trip form
// (fmt "{}"), so pandas, gnuplot and spreadsheets read it as is and nothing is lost.
#pragma once

#include <string>

#include "fdcmac/io/table.hpp"

namespace fdcmac {

std::string to_csv(const Table& table);

}  // namespace fdcmac
