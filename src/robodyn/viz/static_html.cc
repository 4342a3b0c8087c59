// Static HTML export with de-duplicated mesh payloads.
#include "robodyn/viz/static_html.h"

#include <map>

#include "robodyn/viz/base64.h"
#include "robodyn/viz/value.h"
#include "robodyn/viz/web_assets.h"

namespace robodyn::viz {
namespace {

struct BlobTable {
  std::map<std::vector<std::uint8_t>, std::size_t> index;
  std::vector<const std::vector<std::uint8_t>*> order;
  std::size_t references = 0;

  // Replaces `holder.data` by `holder.data_ref` when it is a mesh payload.
  void externalize(Value& holder) {
    if (!holder.is_map() || !holder.find("data")) return;
    const Value* type = holder.find("type");
    if (!type || !type->is_string()) return;
    if (type->as_string() != "_meshfile_geometry" && type->as_string() != "_meshfile_object") return;
    Map& m = holder.as_map();
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (it->first != "data") continue;
      auto bytes = encode(it->second);
      auto [pos, inserted] = index.try_emplace(std::move(bytes), order.size());
      if (inserted) order.push_back(&pos->first);
      ++references;
      m.erase(it);
      m.emplace_back("data_ref", Value(static_cast<std::int64_t>(pos->second)));
      return;
    }
  }
};

std::string escape_script(std::string_view js) {
  // "</script" would end the inline script early; "<\/script" is the same JS text.
  std::string out;
  out.reserve(js.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    if (js[i] == '<' && i + 1 < js.size() && js[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += js[i];
    }
  }
  return out;
}

}  // namespace

std::string static_html(const std::vector<Message>& messages, StaticHtmlStats* stats) {
  BlobTable blobs;
  std::vector<std::string> encoded;
  encoded.reserve(messages.size());
  for (const auto& m : messages) {
    Value v = decode(*m);
    const Value* type = v.find("type");
    if (type && type->is_string() && type->as_string() == "set_object") {
      Map& top = v.as_map();
      for (auto& [k, object] : top) {
        if (k != "object" || !object.is_map()) continue;
        for (auto& [key, field] : object.as_map()) {
          if (key == "geometries" && field.is_array())
            for (auto& g : field.as_array()) blobs.externalize(g);
          if (key == "object") blobs.externalize(field);
        }
      }
      encoded.push_back(base64_encode(encode(v)));
    } else {
      encoded.push_back(base64_encode(*m));
    }
  }
  if (stats) *stats = {messages.size(), blobs.references, blobs.order.size()};

  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<title>robodyn viewer (static)</title>\n"
          "<style>html,body{margin:0;height:100%;overflow:hidden}#viewer{width:100%;height:100%}</style>\n"
          "</head>\n<body>\n<div id=\"viewer\"></div>\n<script>\n";
  html += escape_script(viewer_bundle());
  html += "\n</script>\n<script>\nwindow.robodyn_viewer = RobodynViewer.start_static(document.getElementById(\"viewer\"), {\n  blobs: [";
  for (std::size_t i = 0; i < blobs.order.size(); ++i) {
    html += i ? ",\n    \"" : "\n    \"";
    html += base64_encode(*blobs.order[i]);
    html += '"';
  }
  html += "],\n  messages: [";
  for (std::size_t i = 0; i < encoded.size(); ++i) {
    html += i ? ",\n    \"" : "\n    \"";
    html += encoded[i];
    html += '"';
  }
  html += "]\n});\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace robodyn::viz
