// The delta filter (h5_delta_filter.h) as an HDF5 filter plugin: the shared
// library that libhdf5 loads from HDF5_PLUGIN_PATH when it meets filter 305
// in a file, so that h5py and MATLAB read a .delta.h5 log
// (docs/log-format.md). It calls no HDF5 function: the libhdf5 that loads
// it is whichever the reader was built with.
#include <H5PLextern.h>

#include "game/app/h5_delta_filter.h"

extern "C" {

H5PL_type_t H5PLget_plugin_type(void) {
  return H5PL_TYPE_FILTER;
}

const void* H5PLget_plugin_info(void) {
  return hb::game::app::h5_delta_filter_class();
}

}  // extern "C"
