#include "engine/reward/author/instruction_rules.h"

#include "engine/reward/author/body_targets.h"

namespace grove::reward::offline {

std::string side_of(const std::string& span) {
  const std::string s = " " + span + " ";
  auto has = [&](const char* w) { return s.find(std::string(" ") + w + " ") != std::string::npos; };
  bool l = has("left"), r = has("right");
  if (has("both") || has("two") || has("each") || (l && r)) return "both";
  if (l) return "left";
  if (r) return "right";
  if (has("one") || has("a")) return "right";
  return "";
}

bool takes_side(const std::string& s) {
  return s == "raise_arms" || s == "lower_arms" || s == "arms_forward" || s == "wave" || s == "kick" || s == "hop" || s == "box" ||
         s == "one_leg" || s == "lift_leg" || s == "bend_knee" || s == "bend_elbow" || s == "part_target" ||
         s == "kneel" || s == "throw" ||
         s == "part_target_low";
}

namespace {

using Make = std::function<void(const std::smatch&, const ClauseParams&, std::vector<RuleCall>*)>;

RuleCall make_call(const std::string& skill, const std::smatch& m, const ClauseParams& cp) {
  RuleCall r;
  r.call.skill = skill;
  r.call.phrase = m.str(0);
  r.call.degrees = cp.degrees;
  r.call.speed = cp.speed;
  return r;
}

// A skill whose side comes from the matched words (else `fallback`; "" keeps "both").
Make sided(const char* skill, const char* fallback = "", bool both_allowed = true) {
  return [=](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
    RuleCall r = make_call(skill, m, cp);
    std::string sd = takes_side(skill) ? side_of(m.str(0)) : "";
    if (!sd.empty() && (both_allowed || sd != "both")) {
      r.call.side = sd;
      r.side_explicit = true;
    } else if (*fallback) {
      r.call.side = fallback;
    }
    out->push_back(r);
  };
}

Make letter() {
  return [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
    RuleCall r = make_call("letter", m, cp);
    r.call.letter = static_cast<char>(std::toupper(m.str(1)[0]));
    out->push_back(r);
  };
}

// Side-word prefix of a limb: " the left", " your two", ...
const std::string W = R"((?: (?:the|your|his|her|its|both|two|one|a|left|right|each))*)";
// Raise modifiers: " up", " in the air", ...; " above the head", " to shoulder height".
const std::string kUp = R"((?: up| high| in the air| to the sky| overhead| straight up))";
const std::string kAbove =
    R"((?: (?:above|over) (?:the |your |his |her )?(?:head|shoulders?)| to shoulder height| to (?:the |your )?shoulders| to (?:the |your )?ceiling))";

std::vector<SkillRule> build() {
  struct Src {
    std::string pattern;
    Make make;
  };
  std::vector<Src> early = {
      {R"( (?:position|put|hold|form|make|bend)(?:s|ing)? (?:the |your |his |her )?(?:body )?(?:in|into)? ?(?:a |the )?(?:shape|form) of (?:a |an |the )?(?:letter )?([a-z]) )",
       letter()},
      {R"( (?:make|form|pose as|shape)(?:s|ing)? (?:a |an |the )?(?:letter )?([a-z])(?: shape)? )", letter()},
      {R"( (?:play|playing|plays) (?:the |a )?(?:suona|flute|trumpet|clarinet|horn|saxophone|oboe) )", sided("instrument")},
      {R"( conduct(?:s|ing)? (?:the |an |a )?(?:orchestra|band|choir|music) )", sided("conduct")},
      {R"( walk(?:s|ing)? like a (?:fashion )?model | catwalk | runway walk )", sided("model_walk")},
      {R"( (?:run|running|runs) (?:jump(?:s|ing)? )?(?:over )?(?:a |the )?hurdles? | hurdl(?:e|es|ing) | (?:jump|jumping|jumps|leap|leaping) (?:over )?(?:a |the )?hurdles? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("locomotion", m, cp);
         r.call.direction = "forward";
         r.call.speed = 3.0;
         out->push_back(r);
         out->push_back(make_call("hurdle", m, cp));
       }},
      {R"( (?:jump|jumping|skip|skipping) (?:the |a )?rope )", sided("jump_rope")},
      {R"( (?:sip|sipping|drink|drinking) (?:a |some |the |of )?(?:water|coffee|tea|drink|cup)? )", sided("sip")},
      {R"( swim(?:s|ming)?(?: with (?:the |his |her |both |two )?arms)? | breaststroke | front crawl )", sided("swim")},
      {R"( (?:one |a |the )?hand scratch(?:es|ing)? forward | scratch(?:es|ing)? forward )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("arms_forward", m, cp);
         r.call.side = "right";
         r.side_explicit = true;
         out->push_back(r);
       }},
      // Not "throw your hands up" (raise_arms).
      {R"( throw(?:s|ing)?(?! (?:your|the|both|his|her) (?:hands|arms)| (?:a |the )?punch)(?: (?:a|the) (?:ball|stone|rock|javelin|frisbee))? )",
       sided("throw", "right", false)},
      {R"( (?:throw|throws|throwing) (?:a |the )?punch(?:es)? )", sided("box")},
      {R"( (?:hurrah|hooray|hurray|cheer|cheering|cheers)(?: with (?:the |both |two )?arms)? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("raise_arms", m, cp);
         r.call.relation = "head";
         out->push_back(r);
       }},
      {R"( (?:shadow ?)?(?:box|boxing|boxes|punch|punching|punches|jab|jabbing)(?: with (?:the |both |two |your )*(?:arms|hands|fists))?(?: forward)? )",
       sided("box")},
      {R"( (?:jump|jumping|jumps|hop|hopping) (?:in place|on the spot|up-and-down|on the same spot) )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("jump", m, cp);
         r.call.direction = "in_place";
         out->push_back(r);
       }},
  };
  std::vector<Src> late = {
      {R"( (?:stand|standing|stands|balance|balancing) on (?:one|a single|the left|the right|left|right|your left|your right|his left|his right|her left|her right|just one) (?:leg|foot) | flamingo )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("one_leg", m, cp);
         // The supporting leg: as named, else the left one.
         std::string sd = side_of(m.str(0));
         r.side_explicit = sd == "left" || m.str(0).find("right") != std::string::npos;
         r.call.side = m.str(0).find("right") != std::string::npos ? "right" : "left";
         out->push_back(r);
       }},
      {R"( (?:stand|standing|stands|stay|staying|stays|remain|remaining|remains|hold|holding)(?: (?:perfectly|very|completely|totally))? (?:still|motionless|steady|upright|straight|tall|at attention) | (?:stand|standing|stands) up(?: straight)? | stand straight | freeze | be still | (?:stand|standing|stands) )",
       sided("stand_still")},
      {R"( hop(?:s|ping)?(?: on (?:one|the left|the right|left|right|your left|your right) (?:leg|foot))? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         // The supporting leg: as named ("one leg" does not say which), else the left one.
         RuleCall r = make_call("hop", m, cp);
         const std::string span = m.str(0);
         bool l = span.find(" left ") != std::string::npos, rt = span.find(" right ") != std::string::npos;
         r.call.side = rt && !l ? "right" : "left";
         r.side_explicit = l != rt;
         out->push_back(r);
       }},
      {R"( (?:jump|jumping|jumps|leap|leaping|leaps)(?: (forward|forwards|ahead|backward|backwards|up|high))? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("jump", m, cp);
         std::string d = m.str(1);
         r.call.direction = d.rfind("forward", 0) == 0 || d == "ahead" ? "forward"
                            : d.rfind("backward", 0) == 0             ? "backward"
                                                                      : "in_place";
         out->push_back(r);
       }},
      {R"( (?:take |takes |taking )?(?:a |a few |some )?(walk|walking|walks|run|running|runs|jog|jogging|jogs|sprint|sprinting|sprints|march|marching|step|stepping|steps|move|moving|moves|shuffle|shuffling|go|going|head|heading)(?: (?:forward|forwards|ahead|straight|backward|backwards|back|sideways|to the left|to the right|left|right))* )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("locomotion", m, cp);
         std::string v = m.str(1), span = m.str(0);
         bool run = v.rfind("run", 0) == 0 || v.rfind("sprint", 0) == 0;
         bool jog = v.rfind("jog", 0) == 0;
         r.call.speed = cp.speed > 0 ? cp.speed : (run ? 3.0 : jog ? 2.0 : 1.0) * cp.speed_factor;
         r.call.direction = "forward";
         if (span.find("backward") != std::string::npos || span.find(" back ") != std::string::npos)
           r.call.direction = "backward";
         if (span.find("sideways") != std::string::npos || span.find(" left") != std::string::npos) r.call.direction = "left";
         if (span.find(" right") != std::string::npos) r.call.direction = "right";
         out->push_back(r);
       }},
      {R"( (?:turn|turning|turns|spin|spinning|spins|rotate|rotating|rotates)(?: (?:around|round|left|right|in place|to the left|to the right|to your left|to your right|on the spot))* )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("turn", m, cp);
         r.call.direction = m.str(0).find("right") != std::string::npos ? "right" : "left";
         out->push_back(r);
       }},
      {R"( (?:wave|waving|waves))" + W + R"((?: (?:hand|hands|arm|arms))?(?: (?:hello|goodbye|hi|bye))? )",
       sided("wave", "right")},
      {R"( (?:clap|clapping|claps|applaud|applauding|applauds)(?: (?:the |your |his |her )?hands)? )", sided("clap")},
      {R"( (?:kick|kicking|kicks)(?: (?:with|using))?)" + W + R"((?: (?:leg|foot))?(?: forward| high| up)? )",
       sided("kick", "right", false)},
      {R"( t-?pose | t pose | (?:spread|stretch|extend|hold|put|raise|open)(?:s|ing)?(?: (?:the|your|his|her|both|two))? arms (?:out )?(?:to the sides?|to your sides|sideways|out|wide|horizontally) (?!in front|front)| arms (?:out )?(?:to the sides?|sideways|out wide) )",
       sided("t_pose")},
      // "bend the right knee": one knee flexed; both knees is a squat.
      {R"( (?:bend|bending|bends|flex|flexing|flexes)(?: (?:the|your|his|her|both|two|one|a|left|right|each))* (?:knees?|legs?) )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         std::string sd = side_of(m.str(0));
         bool plural = m.str(0).find("knees") != std::string::npos || m.str(0).find("legs") != std::string::npos;
         if (sd == "both" || (sd.empty() && plural)) {
           out->push_back(make_call("squat", m, cp));
           return;
         }
         RuleCall r = make_call("bend_knee", m, cp);
         r.call.side = sd.empty() ? "right" : sd;
         r.side_explicit = !sd.empty();
         out->push_back(r);
       }},
      {R"( (?:bend|bending|bends|flex|flexing|flexes)(?: (?:the|your|his|her|both|two|one|a|left|right|each))* (?:elbows?|arms?) )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("bend_elbow", m, cp);
         std::string sd = side_of(m.str(0));
         bool plural = m.str(0).find("elbows") != std::string::npos || m.str(0).find("arms") != std::string::npos;
         r.call.side = !sd.empty() ? sd : plural ? "both" : "right";
         r.side_explicit = !sd.empty();
         out->push_back(r);
       }},
      {R"( (?:take|takes|taking) a bow )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("bend", m, cp);
         r.call.direction = "forward";
         r.call.degrees = cp.degrees > 0 ? cp.degrees : 60.0;
         out->push_back(r);
       }},
      {R"( (bow|bowing|bows|bend|bending|bends|lean|leaning|leans|tilt|tilting|tilts)(?: your body| the body| yourself| your torso| the torso| your upper body)?(?: (?:down|over|forward|forwards|backward|backwards|back|sideways|to the left|to the right|left|right|at the waist|at the hips|from the waist))* )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("bend", m, cp);
         std::string v = m.str(1), span = m.str(0);
         bool lean = v.rfind("lean", 0) == 0 || v.rfind("tilt", 0) == 0;
         r.call.direction = "forward";
         if (span.find(" back") != std::string::npos) r.call.direction = "backward";
         if (span.find("left") != std::string::npos || span.find("sideways") != std::string::npos) r.call.direction = "left";
         if (span.find("right") != std::string::npos) r.call.direction = "right";
         r.call.degrees = cp.degrees > 0 ? cp.degrees : (lean ? 30.0 : 60.0);
         out->push_back(r);
       }},
      {R"( (?:squat|squatting|squats|crouch|crouching|crouches|do a squat|do squats)(?: down)? )", sided("squat")},
      {R"( (?:kneel|kneeling|kneels)(?: down)?(?: on(?: (?:one|both|the|your|his|her|left|right))+ knees?)? | (?:get |go )?(?:down )?on(?: (?:one|both|his|her|your|the|left|right))+ knees? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         // Only a named side ("on your right knee") picks a knee; "one knee" does not say which.
         RuleCall r = make_call("kneel", m, cp);
         const std::string span = m.str(0);
         bool l = span.find(" left ") != std::string::npos, rt = span.find(" right ") != std::string::npos;
         if (l != rt) {
           r.call.side = l ? "left" : "right";
           r.side_explicit = true;
         }
         out->push_back(r);
       }},
      {R"( (?:sit|sitting|sits)(?: down| up)?(?: on (?:a|the) (?:chair|floor|ground))? | take a seat )", sided("sit")},
      {R"( (?:lie|lying|lies|lay|laying)(?: down)?(?: flat)?(?: on (?:the )?(?:floor|ground))?(?: (?:on (?:your |the |his |her )?(back|front|belly|stomach|tummy)|(face up|face down)))?(?: on (?:the )?(?:floor|ground))? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("lie", m, cp);
         std::string where = m.str(1).empty() ? m.str(2) : m.str(1);
         if (where == "back" || where == "face up") r.call.direction = "back";
         else if (!where.empty()) r.call.direction = "front";
         out->push_back(r);
       }},
      {R"( (?:stretch|stretching|extend|extending|reach|reaching|hold|holding|point|pointing|put|raise|raising|lift|lifting))" + W +
           R"((?: (?:arms?|hands?))? (?:forward|forwards|out in front|in front|straight ahead|ahead)(?: of (?:you|yourself|the body|your body))? | (?:arms?|hands?)(?: stretched| extended| held| straight| pointing| out)? (?:forward|forwards|in front|out in front)(?: of (?:you|yourself))? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("arms_forward", m, cp);
         std::string sd = side_of(m.str(0));
         bool singular = (m.str(0).find(" arm ") != std::string::npos || m.str(0).find(" hand ") != std::string::npos);
         r.call.side = !sd.empty() ? sd : singular ? "right" : "both";
         r.side_explicit = !sd.empty();
         out->push_back(r);
       }},
      {R"( (?:raise|raising|raises|lift|lifting|lifts|raise up|raises up|lift up|lifts up|lifting up|put up|puts up|hold up|holds up|reach up|reaching up|stick up))" + W +
           R"( (?:arms?|hands?))" + kUp + R"(*)" + kAbove + R"(? | (?:put|puts|putting|hold|holds|holding|stick|sticks|sticking|throw|throws|throwing|reach|reaches|reaching|keep|keeps|keeping|get|gets))" +
           W + R"( (?:arms?|hands?)(?:)" + kUp + R"(|)" + kAbove + R"()+ | (?:arms?|hands?)(?: up)?)" + kAbove +
           R"( | (?:arms?|hands?) up | (?:reach|reaches|reaching|stretch|stretches|stretching) up(?: high)?(?: to the sky| to the ceiling)? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("raise_arms", m, cp);
         const std::string span = m.str(0);
         std::string sd = side_of(span);
         bool plural = span.find("arms") != std::string::npos || span.find("hands") != std::string::npos;
         r.call.side = !sd.empty() ? sd : plural ? "both" : "right";
         r.side_explicit = !sd.empty();
         r.call.relation = span.find("shoulder") != std::string::npos ? "shoulders" : "head";
         out->push_back(r);
       }},
      {R"( (?:lower|lowering|lowers|drop|dropping|drops|put down|puts down|relax|relaxing|relaxes))" + W +
           R"( (?:arms?|hands?)(?: down)?(?: to (?:the |your )?sides?| by (?:the |your )?sides?| below (?:the |your )?(?:shoulders?|waist|hips?))? | (?:arms?|hands?) down(?: by (?:the |your )?sides?)? | (?:put|puts|putting|bring|brings|bringing|let|lets|letting))" +
           W + R"( (?:arms?|hands?) down(?: by (?:the |your )?sides?| to (?:the |your )?sides?)? )",
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         RuleCall r = make_call("lower_arms", m, cp);
         std::string sd = side_of(m.str(0));
         bool plural = m.str(0).find("arms") != std::string::npos || m.str(0).find("hands") != std::string::npos;
         r.call.side = !sd.empty() ? sd : plural ? "both" : "right";
         r.side_explicit = !sd.empty();
         out->push_back(r);
       }},
      {R"( (?:raise|raising|raises|lift|lifting|lifts|pick up|picks up|bring up|brings up))" + W + R"( (?:legs?|knees?|foot|feet|thighs?)(?: up| high)?(?: off the (?:ground|floor))? )",
       sided("lift_leg", "right", false)},
  };
  std::vector<SkillRule> rules;
  for (auto& s : early) rules.push_back({std::regex(s.pattern), s.make});
  for (auto& r : body_target_rules()) rules.push_back(std::move(r));
  for (auto& s : late) rules.push_back({std::regex(s.pattern), s.make});
  return rules;
}

}  // namespace

const std::vector<SkillRule>& skill_rules() {
  static const std::vector<SkillRule> rules = build();
  return rules;
}

}  // namespace grove::reward::offline
