def compute_reward(body_pos: torch.Tensor, body_vel: torch.Tensor):
    h = body_pos[:, 2, 2]
    still = torch.exp(-torch.linalg.norm(body_vel, dim=2).mean(dim=1))
    c = torch.zeros(h.shape[0], device="cuda:0")
    comps = {"height": h, "still": still,}
    return h + still + c, comps
