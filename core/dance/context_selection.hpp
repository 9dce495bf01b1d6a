#pragma once
// A context without some descriptors: the rows named are left out of every training context, the
// others (and the constant unit after them) pass unchanged. The beat clock's outputs may be left
// out as well, to measure what one of them adds to the dance. It is a ContextProjection whose Q is
// rows of the identity, so a model trained on the smaller context is unfolded onto the full one
// (context_projection.hpp), with zero weights on the rows left out. Used to keep out the descriptors that
// a phase vocoder's texture moves most, which the model would otherwise hear as another song.
#include "dance/context_projection.hpp"

#include <string>
#include <vector>

namespace groovenet::dance {

// `full_rows`: the context's size, constant unit included; `descriptor_rows`: how many of its
// first rows are descriptors; `clock_rows`: how many rows after them are the beat clock's outputs.
// Those rows may be left out, the constant unit never. Throws groovenet::Error when an index is
// outside them or named twice, or when every descriptor would be left out.
ContextProjection leave_out_context_rows(int full_rows, int descriptor_rows, const std::vector<int>& left_out, int clock_rows = 0);

// Indices of `names` in `all_names`; throws groovenet::Error naming the first unknown or repeated one.
std::vector<int> descriptor_indices(const std::vector<std::string>& names, const std::vector<std::string>& all_names);

}  // namespace groovenet::dance
