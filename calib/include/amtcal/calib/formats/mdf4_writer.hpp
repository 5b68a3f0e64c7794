// Writes one ASAM MDF 4.10 measurement: one data group with one channel group, a float64 time
// master `t` (s, sync type time) and one float64 channel per column, each with unit (the CN
// block's unit TX, as MDF 4.1 defines it) and comment; the header comment carries free text and
// key=value properties as MD XML (<HDcomment><TX/><common_properties><e name=.../>). One
// uncompressed DT block. docs/TRACE_FORMAT.md "MDF4 measurements".
#ifndef AMTCAL_CALIB_MDF4_WRITER_HPP
#define AMTCAL_CALIB_MDF4_WRITER_HPP

#include <string>
#include <utility>
#include <vector>

namespace amtcal::calib::mdf4 {

struct OutputChannel {
  std::string name, unit, comment;
  const std::vector<double>* values;  ///< one per time sample
};

struct OutputMeasurement {
  std::string header_text;
  std::vector<std::pair<std::string, std::string>> properties;
  const std::vector<double>* time_s;
  std::vector<OutputChannel> channels;
};

/// The file's bytes; throws std::invalid_argument when a channel has not one value per sample.
std::string format_mdf4(const OutputMeasurement& m);

}  // namespace amtcal::calib::mdf4

#endif  // AMTCAL_CALIB_MDF4_WRITER_HPP
