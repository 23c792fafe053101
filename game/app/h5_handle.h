#pragma once
// An HDF5 identifier closed when it goes out of scope; for the .h5 log's
// writer and reader only (libhdf5 is hb_app's private dependency).

#include <hdf5.h>

#include <string>
#include <utility>

namespace hb::game::app {

class H5Handle {
 public:
  H5Handle() = default;
  H5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  // gives up the identifier unclosed, for a caller that closes it itself
  // and needs the result
  hid_t release() noexcept { return std::exchange(id_, H5I_INVALID_HID); }
  void reset() noexcept {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// our errors name the file and the field; libhdf5's own error stack on
// stderr would only add lines
inline void silence_h5_errors() noexcept {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// the attributes of an .h5 log's file that say how a failed run ended
// (the CSV's "# run ended" line): empty reason for a run that ended as asked
inline constexpr const char* kRunEndedAttribute = "run_ended";
inline constexpr const char* kRunEndedAtAttribute = "run_ended_t_s";

struct H5RunEnd {
  std::string reason;
  double t_s = 0.0;
};

// a variable-length UTF-8 string attribute; false when it cannot be written
bool write_h5_string_attribute(hid_t object, const char* name, const std::string& value);
bool write_h5_number_attribute(hid_t object, const char* name, hid_t type, const void* value);
// the run's end from the file's attributes (log_h5.cpp)
H5RunEnd read_h5_run_end(hid_t file);
// the delta filter of .delta.h5 logs (h5_delta_filter.h) registered with
// this process's libhdf5, once; false when libhdf5 refused it (log_h5.cpp)
bool register_h5_delta_filter() noexcept;

}  // namespace hb::game::app
