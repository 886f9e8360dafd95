#pragma once
// The few pieces of JSON text the glTF writer needs: a quoted string, a number, a list. No
// JSON library: the glTF JSON is small and written once.
#include <string>
#include <vector>

namespace emusim {

// A JSON string literal: quotes, backslashes and control characters escaped (UTF-8 passes).
std::string jsonString(const std::string& text);
// A number, %.17g (it reads back as the same double). Throws emusim::Error naming `what` if it
// is not finite (JSON has no NaN or infinity).
std::string jsonNumber(double value, const std::string& what = "a number");
// "[a,b,c]" of already formatted items; "{a,b}" likewise.
std::string jsonList(const std::vector<std::string>& items);
std::string jsonObject(const std::vector<std::string>& members);
// "\"key\":value" (value already JSON).
std::string jsonMember(const std::string& key, const std::string& value);

}  // namespace emusim
