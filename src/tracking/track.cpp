#include "mrtt/tracking/track.hpp"

#include "enum_names.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<TrackStatus, 3> status_names{{
    {TrackStatus::tentative, "tentative"},
    {TrackStatus::confirmed, "confirmed"},
    {TrackStatus::deleted, "deleted"},
}};

}  // namespace

std::string_view to_string(TrackStatus status) { return detail::name_of(status_names, status); }

}  // namespace mrtt
