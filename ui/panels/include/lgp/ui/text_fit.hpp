#pragma once
// Text that fits the width it is given: the panels use these instead of raw ImGui::Text where a
// line can be longer than its panel at 1024x600 (text_fit_test.cpp renders every panel at both
// sizes and fails on any cut line).
//
// - Wrapped text breaks at spaces only. ImGui's TextWrapped also breaks after '.' and ',', which
//   splits numbers ("21.\n9935").
// - Elided text ends in "..." where it is cut, and shows the whole text in a tooltip on hover.
// - Rows of buttons and checkboxes go on to the next line when the next item does not fit.
//
// Main thread, inside an ImGui frame (measuring needs the current font).

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

struct ImVec2;
struct ImVec4;

namespace lgp::ui {

/// Where `text` breaks into lines no wider than `firstWidth` pixels (the first line) and
/// `laterWidth` (the others; <= 0: the same) at the current font: at spaces (the space dropped),
/// at '\n', and inside a word only when the word alone is wider than a line.
std::vector<std::string> wrapAtSpaces(std::string_view text, float firstWidth,
                                      float laterWidth = 0);

/// `text` cut to `width` pixels with "..." at the end, or whole when it fits.
std::string elide(const std::string& text, float width);

/// The first of `choices` (longest first) that fits `width` pixels; "" when none does.
std::string firstThatFits(std::initializer_list<std::string> choices, float width);

/// Text wrapped at spaces to the content region's width (ImGui::TextWrapped's place), in the
/// style colour or `colour` when given. `indent`: later lines start this many pixels further in.
void textWrapped(const std::string& text, float indent = 0);
void textWrappedColoured(const ImVec4& colour, const std::string& text, float indent = 0);

/// textWrapped in the style's disabled colour (hints, empty states).
void textDisabledWrapped(const std::string& text);
/// textWrapped of a printf-style format (ImGui::TextWrapped's drop-in).
void textWrappedf(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// One line: `text` elided to the width left on the line; the whole text in a tooltip when
/// it was cut and the mouse is on it. Returns whether it was cut.
bool textElided(const std::string& text);

/// Before an item `width` pixels wide that would follow the last one on the same line: stays on
/// the line (ImGui::SameLine) when it fits, else the item starts the next line.
void sameLineIfFits(float width);
/// The width of a button with `label` (frame padding included).
float buttonWidth(const char* label);
/// The width of a widget whose frame is `itemWidth` pixels with `label` after it (the text
/// before "##").
float labelledWidth(float itemWidth, const char* label);
/// The width of a checkbox with `label`.
float checkboxWidth(const char* label);

/// The last item (an input field) scrolls its own text: TextAudit does not count its text as
/// cut. A tooltip shows `full` on hover when it is wider than the field.
void fieldScrollsText(const std::string& full);
/// The rectangles fieldScrollsText marked in this frame (TextAudit reads them); the workbench
/// clears them at the start of every frame.
struct TextExemption {
  float x0, y0, x1, y1;
};
std::vector<TextExemption>& textExemptions();

}  // namespace lgp::ui
