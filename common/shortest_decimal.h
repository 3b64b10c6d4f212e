// The shortest decimal text that parses back to exactly a given double, for
// text that is not JSON: CSV cells and settings compared as text.
//
//   ShortestDecimal(60.0);  // "60"
//   ShortestDecimal(0.1);   // "0.1"
//   ShortestDecimal(1e-300);  // "1e-300"
//
// Whole numbers up to 2^53 print as integers ("1000000000000000", not
// "1e+15"), as the CSVs always had them; -0.0 is "-0"; NaN and infinities,
// which have no decimal form, are "null", as JSON writes them.
#ifndef PONDER_COMMON_SHORTEST_DECIMAL_H_
#define PONDER_COMMON_SHORTEST_DECIMAL_H_

#include <string>

namespace ponder {

std::string ShortestDecimal(double value);

}  // namespace ponder

#endif  // PONDER_COMMON_SHORTEST_DECIMAL_H_
