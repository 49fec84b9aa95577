#pragma once
// One table of names per enum, beside the enum: what to_string, parsing, the settings registry
// (a named setting's `.names`), the programs' choices and the schema all read. An enum E takes
// part by an ADL-visible function in its own namespace:
//
//   enum class narrow_phase : std::uint8_t { fcl, analytic };
//   inline constexpr std::array<std::string_view, 2> narrow_phase_names{"fcl", "analytic"};
//   constexpr std::span<const std::string_view> enum_names(narrow_phase) { return
//   narrow_phase_names; }
//
// the names in the enum's value order (0, 1, ...). Then
//
//   name_of(narrow_phase::analytic)             // "analytic" (a literal: .data() is a C string)
//   enum_from_name<narrow_phase>("fcl")         // narrow_phase::fcl; std::nullopt if none
//
// Nothing but the standard library.
#include <array> // the tables are std::arrays
#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

namespace pcaprm {

// E has a table of names, found by ADL: enum_names(E{}).
template <class E>
concept named_enum = std::is_enum_v<E> && requires(E e) {
    { enum_names(e) } -> std::convertible_to<std::span<const std::string_view>>;
};

// The name of a value ("unknown" for a value outside the table).
template <named_enum E>
[[nodiscard]] constexpr std::string_view name_of(E e) noexcept {
    const std::span<const std::string_view> names = enum_names(e);
    const auto i = static_cast<std::size_t>(e);
    return i < names.size() ? names[i] : std::string_view("unknown");
}

// The value of a name, or std::nullopt.
template <named_enum E>
[[nodiscard]] constexpr std::optional<E> enum_from_name(std::string_view name) noexcept {
    const std::span<const std::string_view> names = enum_names(E{});
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

} // namespace pcaprm
