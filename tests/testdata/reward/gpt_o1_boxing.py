@torch.jit.script
def compute_llm_reward(self):
    body_pos = self.infos["state_embeds"][:, :15, :3] # [num, 15, 3]
    body_rot = self.infos["state_embeds"][:, :15, 3:7] # [num, 15, 4]
    body_vel = self.infos["state_embeds"][:, :15, 7:10] # [num, 15, 3]
    body_ang_vel = self.infos["state_embeds"][:, :15, 10:13] # [num, 15, 3]

    # Extract positions
    torso_pos = body_pos[:, 1, :] # "torso" is at index 1
    left_hand_pos = body_pos[:, 8, :] # "left_hand" is at index 8
    right_hand_pos = body_pos[:, 5, :] # "right_hand" is at index 5

    # Compute distances to torso
    left_hand_to_torso_dist = torch.norm(left_hand_pos - torso_pos, dim=1)
    right_hand_to_torso_dist = torch.norm(right_hand_pos - torso_pos, dim=1)

    # Compute distance between hands
    hands_distance = torch.norm(left_hand_pos - right_hand_pos, dim=1)

    # Temperature parameters for transformations
    temp_hand_torso = 0.2
    temp_hands = 0.2

    # Compute reward components using exponential decay based on distances
    left_hand_reward = torch.exp(-left_hand_to_torso_dist / temp_hand_torso)
    right_hand_reward = torch.exp(-right_hand_to_torso_dist / temp_hand_torso)
    hands_proximity_reward = torch.exp(-hands_distance / temp_hands)

    # Total reward is the average of the three components
    llm_rewards = (left_hand_reward + right_hand_reward + hands_proximity_reward) / 3.0

    # Dictionary of individual reward components
    reward_components = {
        "left_hand_reward": left_hand_reward,
        "right_hand_reward": right_hand_reward,
        "hands_proximity_reward": hands_proximity_reward
    }

    return llm_rewards
