#include "engine/reward/instruction_parser.h"

#include <functional>
#include <regex>
#include <sstream>

#include "engine/reward/offline_vocabulary.h"

namespace grove::reward::offline {

namespace {

std::string normalize_text(const std::string& in) {
  std::string s;
  for (size_t i = 0; i < in.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(in[i]);
    if (c >= 0x80) {  // curly quotes and other UTF-8: a space
      s += ' ';
      continue;
    }
    if (std::isalnum(c) || c == '.' || c == '/' || c == '-') s += static_cast<char>(std::tolower(c));
    else s += ' ';
  }
  // "t-pose" keeps its hyphen, other hyphens become spaces; trailing dots go.
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '-' && !(i > 0 && s[i - 1] == 't' && (i < 2 || s[i - 2] == ' '))) c = ' ';
    if (c == '.' && !(i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1])) && i + 1 < s.size() &&
                      std::isdigit(static_cast<unsigned char>(s[i + 1]))))
      c = ' ';
    out += c;
  }
  std::string collapsed;
  std::istringstream ws(out);
  std::string w;
  while (ws >> w) collapsed += (collapsed.empty() ? "" : " ") + w;
  return " " + collapsed + " ";
}

std::string side_of(const std::string& span) {
  bool l = span.find(" left") != std::string::npos, r = span.find(" right") != std::string::npos;
  if (span.find(" both") != std::string::npos || span.find(" two") != std::string::npos || (l && r)) return "both";
  if (l) return "left";
  if (r) return "right";
  if (span.find(" one ") != std::string::npos || span.find(" a hand") != std::string::npos) return "right";
  return "";
}

struct Rule {
  std::string pattern;
  std::function<void(const std::smatch&, const std::string& ctx, ParsedInstruction&)> make;
};

double degrees_in(const std::string& s) {
  static const std::regex deg(R"((\d+(?:\.\d+)?) ?(?:degrees?|deg)\b)");
  std::smatch m;
  if (std::regex_search(s, m, deg)) return std::stod(m[1]);
  if (s.find("right angle") != std::string::npos) return 90.0;
  return 0.0;
}

}  // namespace

ParsedInstruction parse_instruction(const std::string& instruction) {
  ParsedInstruction p;
  std::string s = normalize_text(instruction);
  p.normalized = s.substr(1, s.size() > 2 ? s.size() - 2 : 0);
  const std::string whole = s;
  // Global modifiers first.
  double deg = degrees_in(s);
  double speed = 0.0;
  {
    static const std::regex sp(R"((\d+(?:\.\d+)?) ?(?:m/s|ms|meters per second|metres per second|m per s)\b)");
    std::smatch m;
    if (std::regex_search(s, m, sp)) speed = std::stod(m[1]);
  }
  if (std::regex_search(s, std::regex(R"(\b(slowly|slow|gently)\b)"))) p.speed_factor = 0.5;
  if (std::regex_search(s, std::regex(R"(\b(fast|quickly|quick|briskly|rapidly)\b)"))) p.speed_factor = 1.5;
  static const std::regex consume_mods(
      R"(\b(by|at|to)? ?(a right angle|\d+(?:\.\d+)? ?(?:degrees?|deg)|\d+(?:\.\d+)? ?(?:m/s|ms|meters per second|metres per second))\b)");
  s = std::regex_replace(s, consume_mods, " ");

  auto add = [&](SkillCall c, const std::smatch& m) {
    c.phrase = m.str(0);
    if (c.degrees == 0.0) c.degrees = deg;
    if (c.speed == 0.0) c.speed = speed;
    p.skills.push_back(c);
  };
  auto simple = [&](const char* skill) {
    return [&, skill](const std::smatch& m, const std::string& ctx, ParsedInstruction&) {
      SkillCall c;
      c.skill = skill;
      std::string sd = side_of(ctx);
      if (!sd.empty()) c.side = sd;
      add(c, m);
    };
  };
  const std::string W = R"((?: (?:the|your|his|her|its|both|two|one|a|left|right))*)";
  const std::vector<Rule> rules = {
      {R"( (?:position|put|hold|form|make|bend)(?:s|ing)? (?:the |your |his |her )?(?:body )?(?:in|into)? ?(?:a |the )?(?:shape|form) of (?:a |an |the )?(?:letter )?([a-z]) )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "letter";
         c.letter = static_cast<char>(std::toupper(m.str(1)[0]));
         add(c, m);
       }},
      {R"( (?:make|form|pose as|shape)(?:s|ing)? (?:a |an |the )?(?:letter )?([a-z])(?: shape)? )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "letter";
         c.letter = static_cast<char>(std::toupper(m.str(1)[0]));
         add(c, m);
       }},
      {R"( (?:play|playing|plays) (?:the |a )?(?:suona|flute|trumpet|clarinet|horn|saxophone|oboe) )", simple("instrument")},
      {R"( conduct(?:s|ing)? (?:the |an |a )?(?:orchestra|band|choir|music) )", simple("conduct")},
      {R"( walk(?:s|ing)? like a (?:fashion )?model | catwalk | runway walk )", simple("model_walk")},
      {R"( (?:run|running|runs) (?:while |and )?(?:jump(?:s|ing)? )?(?:over )?(?:a |the )?hurdles? | hurdl(?:e|es|ing) )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "locomotion";
         c.direction = "forward";
         c.speed = 3.0;
         add(c, m);
         SkillCall h;
         h.skill = "hurdle";
         add(h, m);
       }},
      {R"( (?:jump|jumping|skip|skipping) (?:the |a )?rope )", simple("jump_rope")},
      {R"( (?:sip|sipping|drink|drinking) (?:a |some |the |of )?(?:water|coffee|tea|drink|cup)? )", simple("sip")},
      {R"( swim(?:s|ming)?(?: with (?:the |his |her |both |two )?arms)? | breaststroke | front crawl )", simple("swim")},
      {R"( (?:one |a |the )?hand scratch(?:es|ing)? forward | scratch(?:es|ing)? forward )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "arms_forward";
         c.side = "right";
         add(c, m);
       }},
      {R"( throw(?:s|ing)?(?: (?:a|the) (?:ball|stone|rock|javelin|frisbee))? )", simple("throw")},
      {R"( (?:hurrah|hooray|hurray|cheer|cheering|cheers)(?: with (?:the |both |two )?arms)? )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "raise_arms";
         c.relation = "head";
         add(c, m);
       }},
      {R"( (?:shadow ?)?(?:box|boxing|boxes|punch|punching|punches|jab|jabbing)(?: with (?:the |both |two |one |his |her |left |right )*(?:arms?|hands?|fists?))?(?: forward)? )",
       simple("box")},
      {R"( (?:jump|jumping|jumps|hop|hopping) (?:in place|on the spot|up and down|on the same spot) )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "jump";
         c.direction = "in_place";
         add(c, m);
       }},
      {R"( (?:stand|standing|stands|balance|balancing) on (?:one|a single|the left|the right|left|right|his left|his right|her left|her right) (?:leg|foot) | flamingo )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "one_leg";
         // The supporting leg: as named, else the left one.
         c.side = m.str(0).find("right") != std::string::npos ? "right" : "left";
         add(c, m);
       }},
      {R"( hop(?:s|ping)?(?: on (?:one|the left|the right|left|right) (?:leg|foot))? )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "hop";
         std::string sd = side_of(m.str(0));
         c.side = sd.empty() || sd == "both" ? "left" : sd;
         add(c, m);
       }},
      {R"( (?:jump|jumping|jumps|leap|leaping|leaps)(?: (forward|forwards|ahead|backward|backwards|up|high))? )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "jump";
         std::string d = m.str(1);
         c.direction = d.rfind("forward", 0) == 0 || d == "ahead" ? "forward" : d.rfind("backward", 0) == 0 ? "backward" : "in_place";
         add(c, m);
       }},
      {R"( (walk|walking|walks|run|running|runs|jog|jogging|jogs|sprint|sprinting|sprints|march|marching|step|stepping|move|moving|shuffle|shuffling)\b(?: (forward|forwards|ahead|straight|backward|backwards|back|sideways|to the left|to the right|left|right))*)",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "locomotion";
         std::string v = m.str(1), span = m.str(0);
         bool run = v.rfind("run", 0) == 0 || v.rfind("sprint", 0) == 0;
         bool jog = v.rfind("jog", 0) == 0;
         c.speed = speed > 0 ? speed : (run ? 3.0 : jog ? 2.0 : 1.0) * p.speed_factor;
         c.direction = "forward";
         if (span.find("backward") != std::string::npos || span.find(" back") != std::string::npos) c.direction = "backward";
         if (span.find("sideways") != std::string::npos || span.find(" left") != std::string::npos) c.direction = "left";
         if (span.find(" right") != std::string::npos) c.direction = "right";
         c.phrase = span;
         p.skills.push_back(c);
       }},
      {R"( (?:turn|turning|turns|spin|spinning|spins|rotate|rotating)(?: (around|left|right|in place|to the left|to the right))* )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "turn";
         c.direction = m.str(0).find("right") != std::string::npos ? "right" : "left";
         add(c, m);
       }},
      {(std::string(R"( (?:wave|waving|waves))") + W + R"((?: (?:hand|hands|arm|arms))?(?: (?:hello|goodbye|hi|bye))? )"),
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "wave";
         std::string sd = side_of(m.str(0));
         c.side = sd.empty() ? "right" : sd;
         add(c, m);
       }},
      {R"( (?:clap|clapping|claps|applaud|applauding)(?: (?:the |your |his |her )?hands)? )", simple("clap")},
      {(std::string(R"( (?:kick|kicking|kicks)(?: (?:with|using))?)") + W + R"((?: (?:leg|foot))?(?: forward| high)? )"),
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "kick";
         std::string sd = side_of(m.str(0));
         c.side = sd.empty() || sd == "both" ? "right" : sd;
         add(c, m);
       }},
      {R"( t-?pose | t pose | (?:spread|stretch|extend|hold|put|raise)(?:s|ing)?(?: (?:the|your|his|her|both|two))? arms (?:out )?(?:to the sides?|sideways|out|wide|horizontally) | arms (?:out )?(?:to the sides?|sideways|out wide) )",
       simple("t_pose")},
      {R"( (bow|bowing|bows|bend|bending|bends|lean|leaning|leans|tilt|tilting)(?: (?:down|over|forward|forwards|backward|backwards|back|sideways|to the left|to the right|left|right))* )",
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "bend";
         std::string v = m.str(1), span = m.str(0);
         bool lean = v.rfind("lean", 0) == 0 || v.rfind("tilt", 0) == 0;
         c.direction = "forward";
         if (span.find("back") != std::string::npos) c.direction = "backward";
         if (span.find("left") != std::string::npos || span.find("sideways") != std::string::npos) c.direction = "left";
         if (span.find("right") != std::string::npos) c.direction = "right";
         c.degrees = deg > 0 ? deg : (lean ? 30.0 : 60.0);
         c.phrase = span;
         p.skills.push_back(c);
       }},
      {R"( (?:squat|squatting|squats|crouch|crouching|crouches)(?: down)? )", simple("squat")},
      {R"( (?:kneel|kneeling|kneels)(?: down)?(?: on (?:one|both|the) knees?)? | (?:get |go )?(?:down )?on (?:one|both|his|her|the) knees? )", simple("kneel")},
      {R"( (?:sit|sitting|sits)(?: down)?(?: on (?:a|the) (?:chair|floor|ground))? )", simple("sit")},
      {R"( (?:lie|lying|lies|lay|laying)(?: down)?(?: on (?:the )?(?:floor|ground|back|his back|her back))? )", simple("lie")},
      {(std::string(R"( (?:raise|raising|raises|lift|lifting|lifts|put up|puts up|hold up|holds up|reach up|reaching up|put|hold))") + W +
        R"( (?:arms?|hands?)(?: up)?(?: (?:above|over) (?:the |your |his |her )?(head|shoulders?))? | (?:arms?|hands?) up | (?:arms?|hands?) (?:above|over) (?:the |your |his |her )?(head|shoulders?) )"),
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "raise_arms";
         std::string sd = side_of(m.str(0));
         c.side = sd.empty() ? "both" : sd;
         std::string rel = m.str(1).empty() ? m.str(2) : m.str(1);
         c.relation = rel.rfind("shoulder", 0) == 0 ? "shoulders" : "head";
         add(c, m);
       }},
      {(std::string(R"( (?:lower|lowering|lowers|drop|dropping|drops|put down))") + W + R"( (?:arms?|hands?)(?: down)?(?: below (?:the )?(?:shoulders?|waist|hips?))? | (?:arms?|hands?) down )"),
       simple("lower_arms")},
      {(std::string(R"( (?:raise|raising|raises|lift|lifting|lifts))") + W + R"( (?:legs?|knees?|foot|feet) )"),
       [&](const std::smatch& m, const std::string&, ParsedInstruction&) {
         SkillCall c;
         c.skill = "lift_leg";
         std::string sd = side_of(m.str(0));
         c.side = sd.empty() || sd == "both" ? "right" : sd;
         add(c, m);
       }},
      {(std::string(R"( (?:stretch|stretching|extend|extending|reach|reaching|hold|holding|point|pointing|put))") + W + R"((?: (?:arms?|hands?))? (?:forward|forwards|in front|straight ahead) | (?:arms?|hands?) (?:forward|forwards|in front) )"),
       simple("arms_forward")},
  };
  // Apply each rule to the remaining text; consumed spans become spaces.
  for (const auto& r : rules) {
    std::regex re(r.pattern);
    for (int guard = 0; guard < 4; ++guard) {
      std::smatch m;
      if (!std::regex_search(s, m, re)) break;
      // Context: the words around the match (for sides like "with the right hand").
      size_t a = static_cast<size_t>(m.position(0));
      std::string ctx = s.substr(a, std::min<size_t>(s.size() - a, m.length(0) + 40));
      r.make(m, ctx, p);
      s = s.substr(0, a) + std::string(" ") + std::string(static_cast<size_t>(m.length(0)) > 1 ? " " : "") +
          s.substr(a + static_cast<size_t>(m.length(0)));
    }
  }
  std::istringstream ws(s);
  std::string w;
  while (ws >> w)
    if (!is_filler_word(w)) p.unknown_words.push_back(w);
  (void)whole;
  return p;
}

}  // namespace grove::reward::offline
