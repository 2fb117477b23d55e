#include "lgp/ui/text_fit.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace lgp::ui {
namespace {

float widthOf(std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; }

}  // namespace

std::vector<std::string> wrapAtSpaces(std::string_view text, float firstWidth, float laterWidth) {
  if (laterWidth <= 0) laterWidth = firstWidth;
  std::vector<std::string> lines;
  auto limit = [&] { return lines.empty() ? firstWidth : laterWidth; };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::string_view para =
        text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    std::string line;
    std::size_t i = 0;
    while (i < para.size()) {
      std::size_t j = para.find(' ', i);
      if (j == std::string_view::npos) j = para.size();
      std::string_view word = para.substr(i, j - i);
      const std::string candidate =
          line.empty() ? std::string(word) : line + " " + std::string(word);
      if (line.empty() || widthOf(candidate) <= limit()) {
        line = candidate;
      } else {
        lines.push_back(line);
        line = std::string(word);
      }
      // A word wider than a line on its own is cut where it must be.
      while (widthOf(line) > limit() && line.size() > 1) {
        std::size_t k = line.size() - 1;
        while (k > 1 && widthOf(std::string_view(line).substr(0, k)) > limit()) --k;
        lines.push_back(line.substr(0, k));
        line = line.substr(k);
      }
      i = j + 1;
    }
    lines.push_back(line);
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return lines;
}

std::string elide(const std::string& text, float width) {
  if (widthOf(text) <= width) return text;
  const float dots = widthOf("...");
  std::size_t n = text.size();
  while (n > 0 && widthOf(std::string_view(text).substr(0, n)) + dots > width) --n;
  // No half UTF-8 sequence before the dots.
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  if (n == 0) return dots <= width ? "..." : "";
  return text.substr(0, n) + "...";
}

std::string firstThatFits(std::initializer_list<std::string> choices, float width) {
  for (const std::string& c : choices)
    if (widthOf(c) <= width) return c;
  return "";
}

void textWrappedColoured(const ImVec4& colour, const std::string& text, float indent) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  textWrapped(text, indent);
  ImGui::PopStyleColor();
}

void textWrapped(const std::string& text, float indent) {
  const float width = std::max(1.f, ImGui::GetContentRegionAvail().x);
  const std::vector<std::string> lines = wrapAtSpaces(text, width, std::max(1.f, width - indent));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == 1 && indent > 0) ImGui::Indent(indent);
    ImGui::TextUnformatted(lines[i].c_str());
  }
  if (lines.size() > 1 && indent > 0) ImGui::Unindent(indent);
}

void textDisabledWrapped(const std::string& text) {
  textWrappedColoured(ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), text);
}

void textWrappedf(const char* format, ...) {
  char text[2048];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  textWrapped(text);
}

bool textElided(const std::string& text) {
  const float width = std::max(1.f, ImGui::GetContentRegionAvail().x);
  const std::string shown = elide(text, width);
  ImGui::TextUnformatted(shown.c_str());
  const bool cut = shown != text;
  if (cut && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
  return cut;
}

void sameLineIfFits(float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float lastEnd = ImGui::GetItemRectMax().x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (lastEnd + spacing + width <= right) ImGui::SameLine();
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

float labelledWidth(float itemWidth, const char* label) {
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  return itemWidth + (text > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + text : 0);
}

float checkboxWidth(const char* label) {
  const ImGuiStyle& s = ImGui::GetStyle();
  const float box = ImGui::GetFrameHeight();
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  return box + (text > 0 ? s.ItemInnerSpacing.x + text : 0);
}

std::vector<TextExemption>& textExemptions() {
  static std::vector<TextExemption> rects;
  return rects;
}

void fieldScrollsText(const std::string& full) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  textExemptions().push_back({a.x, a.y, b.x, b.y});
  if (ImGui::IsItemHovered() && !ImGui::IsItemActive() &&
      widthOf(full) + 2 * ImGui::GetStyle().FramePadding.x > b.x - a.x)
    ImGui::SetTooltip("%s", full.c_str());
}

}  // namespace lgp::ui
