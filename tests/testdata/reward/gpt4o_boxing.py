@torch.jit.script
def compute_boxing_reward(
    self
) -> Tuple[torch.Tensor, Dict[str, torch.Tensor]]:
    body_pos = self._rigid_body_pos # [num, 15, 3]
    body_rot = self._rigid_body_rot # [num, 15, 4]
    body_vel = self._rigid_body_vel # [num, 15, 3]
    body_ang_vel = self._rigid_body_ang_vel # [num, 15, 3]

    left_shoulder_vel = body_vel[:, 6, :]
    right_shoulder_vel = body_vel[:, 3, :]
    left_elbow_vel = body_vel[:, 7, :]
    right_elbow_vel = body_vel[:, 4, :]
    left_wrist_vel = body_vel[:, 8, :]
    right_wrist_vel = body_vel[:, 5, :]

    # Reward for arm movement (boxing punches)
    arm_movement_reward = (
        torch.norm(left_shoulder_vel, dim=1)
        + torch.norm(right_shoulder_vel, dim=1)
        + torch.norm(left_elbow_vel, dim=1)
        + torch.norm(right_elbow_vel, dim=1)
        + torch.norm(left_wrist_vel, dim=1)
        + torch.norm(right_wrist_vel, dim=1)
    )

    # Maintain balance by keeping pelvis stable
    pelvis_pos = body_pos[:, 0, :]
    pelvis_stability_reward = -torch.abs(pelvis_pos[:, 2] - 1.0) # Assuming 1.0 is the desired pelvis height

    # Encourage facing forward by aligning the pelvis rotation with the forward direction
    forward_direction = torch.tensor([0.0, 0.0, 1.0], device=body_rot.device)
    pelvis_rot = body_rot[:, 0, :]
    facing_reward = torch.sum(pelvis_rot[:, :3] * forward_direction, dim=1)

    # Transform rewards with temperature parameters
    arm_movement_temp = 0.1
    stability_temp = 0.1
    facing_temp = 0.1

    arm_movement_reward = torch.exp(arm_movement_reward * arm_movement_temp)
    pelvis_stability_reward = torch.exp(pelvis_stability_reward * stability_temp)
    facing_reward = torch.exp(facing_reward * facing_temp)

    # Total reward
    total_reward = arm_movement_reward + pelvis_stability_reward + facing_reward

    reward_components = {
        "arm_movement_reward": arm_movement_reward,
        "pelvis_stability_reward": pelvis_stability_reward,
        "facing_reward": facing_reward,
    }

    return total_reward, reward_components
