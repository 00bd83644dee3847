import torch
from typing import Tuple, Dict

SMPL_BONE_ORDER_NAMES = ["pelvis", "torso", "head", "right_upper_arm", "right_lower_arm", "right_hand",
                         "left_upper_arm", "left_lower_arm", "left_hand", "right_thigh", "right_shin",
                         "right_foot", "left_thigh", "left_shin", "left_foot"]

@torch.jit.script
def compute_reward(self) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:
	pos = self.infos["state_embeds"][:, :15, :3]
	hand = pos[:, SMPL_BONE_ORDER_NAMES.index("left_hand"), :]
	d = torch.norm(hand - pos[:, 2, :], dim=1)
	up = torch.exp(-d / math.pi)
	vel = self._rigid_body_vel.norm(dim=-1).mean(dim=1)
	total = up - 0.1 * vel
	return total
