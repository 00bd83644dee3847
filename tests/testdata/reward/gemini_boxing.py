@torch.jit.script
def compute_llm_reward(
    body_pos: torch.Tensor,
    body_rot: torch.Tensor,
    body_vel: torch.Tensor,
    body_ang_vel: torch.Tensor,
) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:
    """
    Reward function for making the humanoid box.

    Args:
        body_pos: Position of each body part.
        body_rot: Rotation of each body part.
        body_vel: Velocity of each body part.
        body_ang_vel: Angular velocity of each body part.

    Returns:
        A tuple containing the total reward and a dictionary of reward components.
    """
    device = body_pos.device

    # Extract left and right hand positions and velocities.
    left_hand_pos = body_pos[:, SMPL_BONE_ORDER_NAMES.index("left_hand"), :]
    right_hand_pos = body_pos[:, SMPL_BONE_ORDER_NAMES.index("right_hand"), :]
    left_hand_vel = body_vel[:, SMPL_BONE_ORDER_NAMES.index("left_hand"), :]
    right_hand_vel = body_vel[:, SMPL_BONE_ORDER_NAMES.index("right_hand"), :]

    # Reward for hands close together (forming a boxing stance).
    hand_dist = torch.norm(left_hand_pos - right_hand_pos, dim=-1)
    hands_together_reward = torch.exp(-hand_dist * 2.0)

    # Reward for hands at head level.
    head_pos = body_pos[:, SMPL_BONE_ORDER_NAMES.index("head"), :]
    left_hand_head_diff = torch.abs(left_hand_pos[:, 1] - head_pos[:, 1]) # y-axis difference
    right_hand_head_diff = torch.abs(right_hand_pos[:, 1] - head_pos[:, 1]) # y-axis difference
    hands_at_head_level_reward = torch.exp(-(left_hand_head_diff + right_hand_head_diff) * 2.0)


    # Reward for minimizing hand velocity (stable boxing stance).
    left_hand_vel_magnitude = torch.norm(left_hand_vel, dim=-1)
    right_hand_vel_magnitude = torch.norm(right_hand_vel, dim=-1)
    hands_velocity_reward = torch.exp(-(left_hand_vel_magnitude + right_hand_vel_magnitude) * 0.5)

    # Combine reward components.
    reward = hands_together_reward + hands_at_head_level_reward + hands_velocity_reward

    # Reward dictionary.
    reward_dict = {
        "hands_together_reward": hands_together_reward,
        "hands_at_head_level_reward": hands_at_head_level_reward,
        "hands_velocity_reward": hands_velocity_reward,
    }

    return reward, reward_dict
