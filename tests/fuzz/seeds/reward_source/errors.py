def helper(x):
    return x * 2

def my_reward(self, body_pos, foo: int):
    y = self.not_an_input + SMPL_BONE_ORDER_NAMES.index("tail")
    return helper(y)
# line 99999999999999999999: a compiler-style reference
