// Posture modes: how a skill relates to standing. One table, read by the posture and
// balance terms every skill's reward gets (reward/posture_reward.h), by the no-fall
// check (eval/) and by the LLM prompt's guidance, so that the three never disagree.
//
//   Stand     stays upright in place (raise arms, wave, clap, one_leg, ...): head height
//             over the feet, capture-point balance, CoM velocity (MJPC Humanoid Stand).
//   Lower     feet stay planted, the body is lowered on purpose (bow, bend, squat, touch
//             the toes): balance and CoM velocity; no head-height term.
//   Move      travels or turns (walk, run, turn): head height and balance; the horizontal
//             CoM velocity belongs to the skill.
//   Airborne  leaves the ground on purpose (jump, hop, jump rope): head height only.
//   Down      ends on the ground (lie, sit, kneel, crawl, fall): the skill's own terms set
//             the target posture; no balance terms and no no-fall check.
#pragma once

#include <string>
#include <vector>

namespace grove::reward {
namespace offline { struct SkillCall; }

enum class PostureMode { Stand, Lower, Move, Airborne, Down };

const char* to_string(PostureMode m);
// Parses "stand", "lower", ...; false on an unknown name.
bool parse_posture_mode(const std::string& s, PostureMode* out);

// The mode of one offline-vocabulary skill (reward/author/term_templates.h names). An unknown
// skill is Stand: a humanoid that is not asked to go down should stay up. `letter` is the
// letter skill's letter: the C is a bend (the trunk forward, the arms curled ahead).
PostureMode posture_for_skill(const std::string& skill, char letter = 0);
// Several skills in one instruction: the one furthest from standing wins
// (Down > Airborne > Move > Lower > Stand).
PostureMode combine(PostureMode a, PostureMode b);
// The skills of an offline parse, with their parameters (the letter).
PostureMode posture_for_calls(const std::vector<offline::SkillCall>& calls);
// From an instruction: the offline parse when it recognises skills, otherwise words that
// ask to go down or leave the ground (lie, sit, kneel, squat, jump, hop, fall, crawl, ...).
PostureMode posture_for_instruction(const std::string& instruction);

// Single support: skills that lift one foot (stand on one leg, hop, kick, lift a knee) carry the body on the other. The balance term then targets that foot from the
// start, so that a planner shifts the weight first and lifting the free foot costs no
// balance (over both feet, lifting one moves the support ~9 cm at once: no sample that
// lifts a foot ever scored better than standing). "left" | "right" | "" (both feet).
std::string support_side_for_skill(const std::string& skill, const std::string& side);
// The instruction's: the one side every single-support skill agrees on, else "".
std::string support_side_for_instruction(const std::string& instruction);

// Wide stance: the foot distance (m) a skill asks for ("make the letter X": 0.5, as its
// feet_apart term), so the stance term holds that width instead of fighting it; 0 = the
// defined pose's width. The widest of the instruction's skills.
constexpr double kLetterXFeetApart = 0.5;  // m sideways between the feet (the template's feet_apart term)
double stance_width_for_skill(const std::string& skill, char letter);
double stance_width_for_instruction(const std::string& instruction);

// Whether the character is expected on its feet (every mode but Down).
inline bool keeps_feet(PostureMode m) { return m != PostureMode::Down; }

}  // namespace grove::reward
